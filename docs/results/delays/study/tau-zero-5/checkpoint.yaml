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

rng: 15443215100779039261 17825972608673436748 1606637742080195815 1637536319739144733 12882472762401432552 825361721540665821 13618916815962039606 4845990134105326935 8521987623431208831 12302915543332525833 9821574045209852189 4396698418156173908 3532490097340544091 1128134300558923788 13380586725772613060 7761139279612318447 4686319468611422988 11055411746602324173 4779351271092981234 4933571844255536251 15002342020950655121 13051047491713822971 5525336981829564312 5787659434942303873 12222261732090600263 13565012055232292091 11336026989147978940 4352024330377679766 11833466891249790992 9244313425580788413 1735981192199603206 4365303890663501888 13196702173699119726 16352329717484278417 28454812952307438 4656792098344271801 11475471777350786914 9788489254584561033 7194958526265684992 15769998451728815217 8004192231675850302 10034894711924998871 10062909512216838357 13595359235596462862 8156628212850074898 10633988579384195048 10764788620005307256 17029108229325760494 17124716002812045613 7551123679938412675 13577989837923164538 3087929018539196168 12262526347105938178 3550358829556158556 4276905345123854 4620969051680762363 6666168296169837553 1309051373243895114 14655348557892289709 2662968743708232951 13137778381058037729 14205353803477113354 1517501683762044832 2191508856438932177 5967179312557044300 12438510177869728747 14349268099342223498 13180741996341339734 11046522707351477717 15459199970519063596 4355558088578712468 15007771020728838898 2234626226822619380 15798241593053147542 418245649836646739 5189690973761635090 9500878502120985640 14370656589175060530 3653188268839855815 238436400944665453 16923420811061308971 4091592058577014653 2449707504336523051 18334322693101860843 4485830109715671863 16746129912826231285 10710647607475311769 6753004625900625287 11784649674613952205 13504075157511049848 2184913067471828591 879085378507668101 13453955586351333835 7662679593187363675 2311087343359554771 2632438631875923889 6281195766991238999 7548823035140355987 14140401418828390743 6912240912434252933 8314935337691528078 18140214512506072199 16457344653149382387 8247157258755849514 10275108108516009697 17488761885459751586 8732566928285666939 1432431113814733648 11280859381053059228 11410443610724611362 15716431848031988176 5028984059885657289 5841387520292230108 11353087088543681017 16231261670081830751 4539816504017155605 861640100083268421 11805776486584927531 8172186302648157735 10315596468206488314 7109959960059143881 6478212489145128596 8101745112197311955 2976676068684501680 1649423700669901860 2802258251963535388 11760642975047352806 2651754227892586772 8869960936333976316 12884397027251650395 13306652359473120657 10423928667206301796 10113707009914699759 17602516310905539843 13718188379527215200 9705970801542806671 15713172559009689086 1012337115954872480 3642922106515169999 14498772033945109386 7533749954553136431 11349496814247403442 9727525414826552930 2674085780221833527 12272321496697154184 5660785836278867831 8459628566460904898 4465518083430166481 1625169120504725484 15673647569089786104 7367002783993953112 3240312144599375492 2068455359321717586 7590572853104345424 15965509667586669381 16132274611379637598 12473936118267864321 12126838237626141202 12696977072157574086 7117627763969188548 4243947618593012621 3703034365548857024 1226188397298963441 9838966329596527808 7648884223849799458 13282307061841181032 15968014297344258427 15691697544431676850 9994787873949343201 14981110639803244265 13690520459372045313 2387295284347509302 14938489936441184487 16196947307004553802 4945911288622484100 13365071360817360818 17898704146362608702 1793272995832241464 8990998456506751134 14506773011759603143 15969187933432369751 5576329348910107496 16471229246267397949 8588269193000353375 11861000380114067771 3491449011039214405 10398424638284436058 10079554670109557597 15377729179301918875 835719333092662720 8162940658521281246 2154967290820424566 9216027870282785871 17498318065268469330 13772004973948252315 13606824612716246091 9776864396688526495 1530401824550411977 5869579300696621876 11298600606425366881 5956263730710184527 14875813304654320430 11203265007744541098 5013994210683605520 4188617946724486296 8787743259116111145 16370604754213206680 6267389219533474022 6688343465424153368 9830518484766118804 16981884552500040749 6908680301448019864 16625354199055220030 13550439185787708746 6450863668284328604 8998559466980325757 12501971361258478789 3768983807732116551 8609792402570814045 1802677005111327091 10079014779179509136 14649266915653170894 8711124986534639875 3787590639173520597 7307952092765933021 2276394762009379378 5214160372509785263 16665454123978358541 6112901821995844916 5219442570482228474 2293933993168892304 6609459794947930743 11218878389237422041 16686479321818258673 1493909802067376175 6757382575199607545 4290374530687154870 14307274204424810866 694963351164975777 11799694255632461873 11156792032112969482 3352103991970876579 886062012989264124 15828218012776241302 784588986602653487 9850620515512610883 10020814093122555560 500355439530283077 15711580627970755279 3439072811857578567 1971299136023581083 10626956515833990526 3248007630919923748 8547166737813851628 12796580251145215487 10844474302921501312 17357499350988003611 2572693196097437563 1978349497065415643 17834358835642362623 2294858598830309266 5186212479522242251 1232515219562566375 4425721830896243615 5132423963215764890 6402115361132244534 737677874031257041 2309018044466528082 492933512202827731 1533670417688790400 14899301495668513784 4022854906304829211 16888816927817674892 3330461287296636485 159058292573939674 4308884495127690099 601683356147398945 10878029961251642900 6082765398833935401 3228600355645804103 7658703665007549731 11909865170012742804 14118454130916127010 12320645147775113353 16666518008837071230 8845057376877105758 5080134296831968461 3148207202974761415 11480518870752052221 8559869938360632345 8129951887007209427 18081976112909221092 16703482079875828400 5514197305067720777 4265170554267217786 5918860876130578957 3158000257907293179 10187759504743142393 18020738992678664214 6023438006030993827 381031841422296391 3913934411313208704 15937015367234652707 15747664529090983621 11786558548787995996 5578315476437668124 1267408219417779294 1264141934559437016 17973427236091339016 12624751646241858036 18320804369292614536 4897142173344010681 184
next_genome_id: 10100
next_species_id: 164
threshold: 6
innovations:
  next_node: 18
  next_innovation: 38
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 14, 30], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [1, 16, 34], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 12, 26], [2, 15, 32], [2, 17, 36], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 8, 21], [10, 8, 23], [11, 8, 25], [12, 7, 27], [13, 8, 29], [14, 7, 31], [15, 6, 33], [16, 7, 35], [17, 5, 37]]
  splits: [[0, 7, 14], [0, 8, 10], [1, 7, 16], [1, 8, 11], [2, 5, 17], [2, 6, 15], [2, 7, 12], [3, 8, 13], [4, 8, 9]]
genomes:
  - id: 10000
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
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196022780775268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789442748765313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.766444991957051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8865949546792806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.500559020148453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8079243588281992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36958886407646074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.112391970811664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9367519427889271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7887589771055161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2134666446717115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3962873402812956, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5557485549285827, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46399230431448346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27462008239737123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
  - id: 10002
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
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2511328296750925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4966930886089433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24694936002058332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13400626618917041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7836525189230654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5373976605051571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9151830853065501, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7159797396573107, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9344511510718899, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3362797282414007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.777237573316514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37869747581360036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28454560270381923, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19642807213721555, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1800093416272097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789442748765313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2391897988099982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9820609684642525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36958886407646074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0155849720748673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9367519427889271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9601619145031068, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7226195078728628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955848461676339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3962873402812956, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.806091283392022, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46399230431448346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27462008239737123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5594487217519393, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.014065502069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8578707094298561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49121321950387736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2947907286510216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3074675613509906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2611703834498047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5436200600941146, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0968825011994687, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41637837685054346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9271550981949053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7648302233679458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.35524806112289775, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7876006319653668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7563744070114456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.713739615434669, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.095326320287134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06313061023636746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04332359485088749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6468415683597102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5722109393743804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2954107816806437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.013716107346590789, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21019111644264066, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7870432783739993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4081327900874048, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7790387261372473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4459089205909226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8682135165217865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2309773579634617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7974966850879757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8949003858640744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.095326320287134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.014703101313833566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8977053242192641, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2954107816806437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5426106063310133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17014815740424027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6349936662352794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5118048513848039, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.500830970061272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8578707094298561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.539781097542566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7046025030489298, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.936547792397982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.508938016399634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8666433825536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4964684677986462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6438619447541378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.936406487413644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6160300570730728, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2511328296750925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3729137568536318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13400626618917041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7836525189230654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.236631463265768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.584290030209701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0238449099734002, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3504786960181953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7887589771055161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955848461676339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37869747581360036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1800093416272097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8103301006106194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8682135165217865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.600536152733087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.649463350077967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9620061500874886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1685166527942452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1669922968367565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7226195078728628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4859989565250704, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6530258939004399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17014815740424027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6166621294351511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5594487217519393, enabled: true}
  - id: 10010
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43158118262203315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6421375357222323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.600536152733087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9820609684642525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9620061500874886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9381490317929804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1897120444124405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2858310132756432, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7226195078728628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7304272324810921, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6530258939004399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1847708527783707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0486490739457621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5594487217519393, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.250609717026356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7779497842639322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49121321950387736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3312928530437635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2168852616864561, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8541992573854031, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0505772640703803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0222254574953356, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8851274118773573, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39486311782798855, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1786629556668679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.366675799607839, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5618248432199651, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4844527823873823, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3923098771061131, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6312114263472572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.260529806697552, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8771131565755405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8385847997325602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7508765248724908, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 10013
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
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2032901529462916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49121321950387736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9725357386888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5436200600941146, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7462467493976517, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8541992573854031, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.012483763960665417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48189421684834777, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3193168654639658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.408920638170463, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7116353192215589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2440220250373826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7563744070114456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24694936002058332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.553648408224223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5373976605051571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1531841021857732, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04332359485088749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3362797282414007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.952032700873108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8771131565755405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8385847997325602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9767176077260635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6484855910268306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4081327900874048, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08883353655709614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4459089205909226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6037945530139461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.187777445916975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29848205539447353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27069394230745536, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3448221112378405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.223934267798225, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4567937879756283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41637837685054346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.794430041945148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7648302233679458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3215780199811596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20215624169972324, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1398065636380608, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.646602708718318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2665277682590286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8578707094298561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38604839458830587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0238449099734002, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5661527778921946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41637837685054346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9271550981949053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8302826380718056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1271327115647254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2549643337167298, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4409141166301863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586415220844257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7779497842639322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4566608510069625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2592265978418612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8106141423305883, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.26550570442768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.810139237072912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.095220592294606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.015631392031086017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8063415217476457, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.298769325954841, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8302826380718056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0206803355824976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6238936440374513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6029325869792095, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4409141166301863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4806972391782556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7608567111455923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4622916018116474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2592265978418612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3367504325798927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.630764098667534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3312928530437635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.584290030209701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3199539120775508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888944893167515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7887589771055161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7800165080587953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3962873402812956, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.806091283392022, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9840582502954589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6238936440374513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45905706830919807, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9082893367117435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.472184475070913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8682135165217865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5536743613147697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4106345155753528, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1503285052898073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9055637756929777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6551760007268286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6248610319399566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5722109393743804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8541992573854031, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6883472737108638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5256671358253671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3565499219139645, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370900880788001, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8782372331285131, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32813720141989633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0300585752905405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.273568097177501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.174763726597698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.382562212898512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26314622890253025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4572685505872584, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.508938016399634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.026050853789925776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7694459611439288, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4964684677986462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0797644234118375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2326068016288877, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5596732488440784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.21561754031166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15179459875701964, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196022780775268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03341923950940828, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7500435550807132, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.933003191345378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12168552887104644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4913864788215077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9986258373755329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9367519427889271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10130572903097212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8899001126142339, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955848461676339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7803831657983866, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46399230431448346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27462008239737123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5941677060344248, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2440220250373826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1723711129241436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.713739615434669, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7080414616427368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04332359485088749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19549810670887935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1328671826079542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7277764348124203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7375213233194564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.716135336355524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7563744070114456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.713739615434669, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6651866641702648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6949458592943711, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7275389698386943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6551760007268286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.014703101313833566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8977053242192641, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6200746545520384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5722109393743804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1322541440619821, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.013716107346590789, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17014815740424027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4081327900874048, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2932193994751033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27347303742213636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7715114081534832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2665277682590286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9018083022704725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6156201220814452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7278689856317893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4844527823873823, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3923098771061131, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3362797282414007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2921401673791014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8302826380718056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9364528695964209, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9214761612656044, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6170493630547711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9635806203615592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8682135165217865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.765309051401629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8578707094298561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1447933199051223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.40587875866171946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.936547792397982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.014703101313833566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4567937879756283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.971082627206185, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9271550981949053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7210714405495069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7537750441766704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6473645844545667, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8668046773069966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24694936002058332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46542736049917927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5373976605051571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16263707326964227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11667881354766674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1325427246047886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6312114263472572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2156826875987594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1578634573295377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8771131565755405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8385847997325602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8297136786898773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0591759598745671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5807560189009614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8578707094298561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5498223977444363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.936547792397982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2309210770043162, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.679016126450375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.777237573316514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5516202774302497, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6430805055473937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.27975196316229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2549643337167298, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24056274122571333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1800093416272097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.472184475070913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8682135165217865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2309773579634617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.649463350077967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1503285052898073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.298477079805777, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7226195078728628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2954107816806437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6530258939004399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.34445934468527123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7870432783739993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05567033625780894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325345979625523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.528009291350658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.17516022989971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5783262418063602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1869111678967796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4844527823873823, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0219605503139881, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3362797282414007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4964684677986462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8771131565755405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8385847997325602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0728472793125114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5596732488440784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.474849955136648, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3003049884084577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.427226201173031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6037945530139461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8578707094298561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5955037646320835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.936547792397982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4567937879756283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03761976486428048, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.006434720123098, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7648302233679458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.00964612384417135, enabled: true}
  - id: 10031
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8084059746977158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9683014624250308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4459089205909226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.766444991957051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5481584355161013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5261697016696808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8949003858640744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07912167058447794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0908782271629567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3448221112378405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5724192616646753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2790581441836097, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5426163590409817, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.794430041945148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6489504177296407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2464326899727517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27462008239737123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196022780775268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.454452829987594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.766444991957051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8184496007210563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6648447611424154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1512032569346355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36958886407646074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9575047820913549, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8176632378702252, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955848461676339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6883472737108638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48189421684834777, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8981336195070111, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2622219217408239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5899572221689462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0591759598745671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9681281409274207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13400626618917041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7836525189230654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.236631463265768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0238449099734002, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5624716786597355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3433851159567425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9154406254211476, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37869747581360036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05386753001458444, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8084059746977158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7790387261372473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4459089205909226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.766444991957051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5608838101158764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5261697016696808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8949003858640744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3448221112378405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5724192616646753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0597069164004207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.794430041945148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8746447678238928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2464326899727517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27462008239737123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2510327378873805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789442748765313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4956298236125125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02480979737695349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5429277450846322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.649463350077967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1503285052898073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.095326320287134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6551760007268286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4161199492806374, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5722109393743804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1874360294466595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3718838116272507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.806091283392022, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46399230431448346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2835660805470999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8366140017523368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5567578202650898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.600536152733087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7617199096343105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6352433841215621, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5373976605051571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7278689856317893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5049013981508783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3923098771061131, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1897120444124405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8771131565755405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8385847997325602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1847708527783707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0486490739457621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5594487217519393, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.384662344895651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06486178724546421, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49121321950387736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36679109795732684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.870043075079464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0026395674932798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41637837685054346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6883472737108638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48189421684834777, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29358059024667454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3656203965558056, enabled: true}
  - id: 10038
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9246117829444871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32813720141989633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3511173545990439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9924293575738514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9733445725682393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.17516022989971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9620061500874886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26314622890253025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4261965311445155, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1897120444124405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.841825302015856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7226195078728628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6438619447541378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0728472793125114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6790979394502921, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0486490739457621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5594487217519393, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32813720141989633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24694936002058332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.273568097177501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.72852684268674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5373976605051571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6318923225260069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4844527823873823, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3923098771061131, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6312114263472572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3362797282414007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6989149410695696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6438619447541378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0728472793125114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5596732488440784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.21561754031166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15179459875701964, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11749278437138815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.713739615434669, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5227970578093218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13131405530770163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1723293959899861, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34275197013994146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3923098771061131, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6312114263472572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3362797282414007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4060771466106317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8771131565755405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.013716107346590789, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9296312298417626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9287039071448611, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4081327900874048, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5112062236365514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.646602708718318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2665277682590286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9163896610462046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4453105186265597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0238449099734002, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4197434160606408, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.369544873610673, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8407897428286775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2760220700557072, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8302826380718056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9674572519266007, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6029325869792095, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7204101256079853, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6074354473476055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49121321950387736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.303151011753779, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33358635540244796, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5436200600941146, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8541992573854031, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6883472737108638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48189421684834777, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34088597910687185, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2511328296750925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6421375357222323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0321492020046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13400626618917041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7836525189230654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8673063372138843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5423808911350998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6530258939004399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1847708527783707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0486490739457621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7374461835330243, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3424362211189955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9664820021891382, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.500559020148453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8079243588281992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2791150881060989, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26314622890253025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5314687779234226, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5113207606109589, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.518230665844009, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7887589771055161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955848461676339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3962873402812956, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.806091283392022, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7516793861716415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.21561754031166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
  - id: 10045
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2440220250373826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1737973065118155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7563744070114456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2309773579634617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1503285052898073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34275197013994146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04332359485088749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8977053242192641, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3069100962829898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4718810423785058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5426106063310133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17014815740424027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8442342187137395, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06879729605803497, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1800093416272097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.031379847677334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.600536152733087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7648890617054904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.502267468507124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.013066716047013871, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.184011758420967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4567937879756283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3461851509505245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41637837685054346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6217291296681449, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7648302233679458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25217010379325216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0486490739457621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2549643337167298, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4409141166301863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586415220844257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7779497842639322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.733102162536786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2592265978418612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3312928530437635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1194493229576299, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.810139237072912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.095220592294606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2608208220641217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7800165080587953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3136656521574934, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3290342863699436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4062606201175447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6238936440374513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45905706830919807, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1800093416272097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1723711129241436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5246541646778986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.602137511415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9620061500874886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34275197013994146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.623026924703926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3069100962829898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43591911204852496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.013716107346590789, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9767176077260635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8653143211962665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4081327900874048, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4409141166301863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7085289507110759, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.758939705587307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.733102162536786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2592265978418612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3312928530437635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1194493229576299, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11458887663019479, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.095220592294606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2699568543924054, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7800165080587953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.068908085998899, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0222254574953356, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2869165335455897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6238936440374513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45905706830919807, enabled: true}
  - id: 10050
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2511328296750925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0591759598745671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13400626618917041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2821138101704908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2947907286510216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4264496700016447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5133494026364395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.041126756610882, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37869747581360036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7850421909983951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05386753001458444, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5127633518223493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6447969617402673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15374249834188847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.273568097177501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.17516022989971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7278689856317893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19797007347452117, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.508938016399634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3362797282414007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6463351025565514, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8771131565755405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8385847997325602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2884567424722895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6213595349187941, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48844101674521, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31353576778589504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5132603453454436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1012296850981025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0591759598745671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49121321950387736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.236631463265768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.196785795937606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5436200600941146, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.777237573316514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6883472737108638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.46762763404299285, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09808197421356263, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05386753001458444, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6067712044231652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.472184475070913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8682135165217865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6490443575230131, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2309773579634617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.856698955267772, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8949003858640744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38223045207904316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3448221112378405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8977053242192641, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.17811186579766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5426106063310133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8746447678238928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42764944304226515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7870432783739993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24694936002058332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7100604046384718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8903627663700049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8546698284301006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3923098771061131, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1602803193815399, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8771131565755405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14514827459986213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6704786910557641, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48511467791423674, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25587207709024545, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8084059746977158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1244967670877193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4459089205909226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2707301777447175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3815142268835152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.187777445916975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0113295905840456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3074675613509906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7917697915701236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0311974295202622, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3560155243451588, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.794430041945148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8746447678238928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2464326899727517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2549643337167298, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2511328296750925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5513730388758773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13400626618917041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5736806068247524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9791766865100178, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.234080464096809, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2505811454215492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.757825080263249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9168653260608404, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7428904711143742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37869747581360036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7470512304187544, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370900880788001, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1004861586007717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8578707094298561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.17516022989971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3074675613509906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8945167730481262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.508938016399634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4526086485076506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4567937879756283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8434652472462447, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6438619447541378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.774424733283806, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5382927631043055, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3679450425603339, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6421375357222323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3160502870271584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4225070750154496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9820609684642525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9620061500874886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.18676346332569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6377925122483344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06914522872793202, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6933673062632955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5171478671586542, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7226195078728628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6530258939004399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4193953553921523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1847708527783707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1809896107606412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5550571465550462, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12579715368466293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586415220844257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7128530636343564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9621651796842912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.713739615434669, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6933561018698595, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5047379485104423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2034689454791043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18198198391298703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04332359485088749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.048891347024917, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3069100962829898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8723393389191262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.188810809153941, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2869165335455897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13599649669552782, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45905706830919807, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0901809088195415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13935769287684657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49121321950387736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9620061500874886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6803424692246981, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7226195078728628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6883472737108638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21777405113902848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8449042637300566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0486490739457621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18788214054094113, enabled: true}
  - id: 10061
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5736071309221256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.646602708718318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1766842646421753, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2665277682590286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.786549283507344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4852503041256937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2938628769071872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6009491049748148, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.369544873610673, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12187881297282299, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.806091283392022, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46399230431448346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27462008239737123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.89653030836065, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697496833933919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1800093416272097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3692641144623259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.600536152733087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.17516022989971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9212011243178022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40404680923372155, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2465236406076894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8731944981103592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7226195078728628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.696110049304627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0728472793125114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1847708527783707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0486490739457621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15179459875701964, enabled: true}
  - id: 10063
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8084059746977158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4805420439141619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7023483266467956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2270824615291005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9957945694261141, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1395970058819609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8949003858640744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9213323498217708, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5724192616646753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.122169518299568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6376226357838659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.909357037236975, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8746447678238928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2464326899727517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07509390801932347, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8084059746977158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7790387261372473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4459089205909226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.08308858872034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0019482116763445134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.187777445916975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4641667224161175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3321293359868571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3221228627159236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9932663973645824, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3448221112378405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5724192616646753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.17811186579766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.794430041945148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8746447678238928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2464326899727517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6009844903605137, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7089631253153375, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370900880788001, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05596528694894154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7919412057630701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14164915655336624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31520015842293364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8928323670262079, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08483695934581714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3923098771061131, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9337317599488433, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3362797282414007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4964684677986462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7535989690033287, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15179459875701964, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4409141166301863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586415220844257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7779497842639322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.733102162536786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2592265978418612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3312928530437635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1194493229576299, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.810139237072912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.993260223697361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4567937879756283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2952572418296753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41637837685054346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9271550981949053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9186186419278488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2869165335455897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1616412771001248, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8084059746977158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7790387261372473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4459089205909226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.766444991957051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7637959062806461, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5261697016696808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8949003858640744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.40363116346803396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4434947709761923, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5724192616646753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.982672522371391, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.17811186579766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.794430041945148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.519138476924524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2464326899727517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27462008239737123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8682135165217865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7108486787739263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6551760007268286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.014703101313833566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1141445258384155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532291148866506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5722109393743804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3473423576054482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4028851171360626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.002416942742646311, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2442375290331498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.559513488896216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3315384845033984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7617199096343105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3502990869598408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5373976605051571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7278689856317893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34498044960576246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6312114263472572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7836765917873834, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8771131565755405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8385847997325602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18387538205505105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8096961516475123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5726760609354593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.28248481911183465, enabled: true}
  - id: 10070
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0254161239987543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.078786554020287, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0439686524481226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2665277682590286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2191855643738312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5575453887842734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26314622890253025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.508938016399634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4964684677986462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0728472793125114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03940243517054154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.21561754031166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15179459875701964, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8084059746977158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7790387261372473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5394614633874846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20868508013455583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9464374297932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5373976605051571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3923098771061131, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4769880905535886, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3362797282414007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.545870043764496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8771131565755405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8385847997325602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9150141407131553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27462008239737123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2818674665156848, enabled: true}
  - id: 10072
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
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3464233286182687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0969116538758226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2947907286510216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.133473520912602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7855946067899362, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8302826380718056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.38083671124014296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4284404746910013, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6421375357222323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24694936002058332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11293893737685956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9820609684642525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.255097856610726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8589322681980599, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14331454328632226, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6312114263472572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9612352540055409, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6459410252620272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6530258939004399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1847708527783707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0486490739457621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5594487217519393, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3620531696872034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6037945530139461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1083711859877998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3074675613509906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.936547792397982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1101761629366067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4567937879756283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7876462886450966, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9271550981949053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7648302233679458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29784945806054286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2549643337167298, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7445073309590888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24694936002058332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7617199096343105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7278689856317893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7831237986364343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0338443102116393, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6312114263472572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5405923768774166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41637837685054346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4462997843860703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7648302233679458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2549643337167298, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3771269378999123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196022780775268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0591759598745671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13400626618917041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.831750388275095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36958886407646074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22286148312237097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7743920728033835, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6318509855526155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955848461676339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23062417535839774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46399230431448346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05386753001458444, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196022780775268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17552587195145203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8131189493331684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.500559020148453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8079243588281992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9935374201210856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0120267646516226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9367519427889271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7887589771055161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1432392347242355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3962873402812956, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.806091283392022, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46399230431448346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09631016353657329, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.26871667930923016, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4409141166301863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586415220844257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.733102162536786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08764550225084206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2819886159787569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.942109039016803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1194493229576299, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.741157626696642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3832845720692638, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.095220592294606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4459818502680244, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5182903483566756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7800165080587953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6883472737108638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0222254574953356, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2869165335455897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6394299854703076, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4227463496715975, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196022780775268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05337447085816094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2813954591713914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.500559020148453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8079243588281992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36958886407646074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4904232133757649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6287773684588847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9367519427889271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9835241841777764, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955848461676339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3962873402812956, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.806091283392022, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46399230431448346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14216425831060256, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2090226420613841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30914089858656374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7277489781036244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7995877979664963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3250420432477665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.649463350077967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.095326320287134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4261965311445155, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.508938016399634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.841825302015856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5722109393743804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6438619447541378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4003771162778166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7870432783739993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 10081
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2511328296750925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5064629414627111, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0591759598745671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5736307672845546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3276254532792091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.242877741179515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.084625077286796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5547999759541784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8541992573854031, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6883472737108638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9945572273239676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28918582111858027, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05386753001458444, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5507661486841058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789442748765313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.766444991957051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.500559020148453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8079243588281992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5960487401329775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.584290030209701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6882701707249654, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6702129698520277, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955848461676339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.350475454870625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.806091283392022, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46399230431448346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6578593946975354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3667026920973546, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.992189186663307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7563744070114456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4368020410253055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6551760007268286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04332359485088749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5722109393743804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3271407880371213, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3217293493482419, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9767176077260635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.926676780272349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2380810653395373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 10084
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1800093416272097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6421375357222323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.600536152733087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2109427717373615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0706556255375888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9620061500874886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5945152786468472, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1897120444124405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8534245686084594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6530258939004399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1847708527783707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0486490739457621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5594487217519393, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12716635939836993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2440220250373826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8502811870403599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7563744070114456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.453873655560877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.053818531793307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.384419040980032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41054277927058536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5322240310839286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04332359485088749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1777941754235784, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3069100962829898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.013716107346590789, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8971164215364192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2390740379494167, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9369102948913994, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0133702032293741, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18066564581398756, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1528944441290805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0591759598745671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13400626618917041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7836525189230654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.236631463265768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0238449099734002, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8915353686762371, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.257150675220475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.777237573316514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4777693188840697, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37869747581360036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.42516263579042507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27576397239730654, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196022780775268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789442748765313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.500559020148453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45268142398770417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.567161996471006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7226195078728628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955848461676339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056596256464735206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1847708527783707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27462008239737123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5594487217519393, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5040178731015383, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8682135165217865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2665277682590286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9163896610462046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5530322900988067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0503220359409788, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8977053242192641, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.369544873610673, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3587810091810827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5426106063310133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6315138030014698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9674572519266007, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.616598952947236, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26144748380758587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8368935074084246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0324317987530067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7836525189230654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.236631463265768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5427263928134927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.936547792397982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.042490809643685, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5409490244988517, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6612632774380187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.777237573316514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7648302233679458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6419823291812594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05386753001458444, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44841812293093586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196022780775268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789442748765313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5571692999210005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.500559020148453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7892694224406924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5235462862993896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04332359485088749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.339665291821884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9314824850442294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3962873402812956, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.806091283392022, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46399230431448346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4081327900874048, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.606066343429279, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5811149243126825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24694936002058332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7617199096343105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05504492166010744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7278689856317893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4261965311445155, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.508938016399634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6312114263472572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.841825302015856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0406254018526595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8771131565755405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.116662699819598, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0728472793125114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.21561754031166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2665277682590286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4671660053376594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3491529019306225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5373976605051571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7278689856317893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4844527823873823, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3923098771061131, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6312114263472572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3362797282414007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4048801084010678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41314424973844244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6029325869792095, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4409141166301863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586415220844257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1107269826383444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7474014113591992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2592265978418612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9396029615260488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3312928530437635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1194493229576299, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.198956894219081, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.41331912572625, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38216262312161303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6479595833717797, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7800165080587953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4480758158223852, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.99868832133593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2869165335455897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3783051313818906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0783057054556544, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8682135165217865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1339940901872785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.649463350077967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2947907286510216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6551760007268286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.014703101313833566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8977053242192641, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2954107816806437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5426106063310133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48189421684834777, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17014815740424027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15418059549928353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7086102775503071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196022780775268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789442748765313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.766444991957051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8034398837118295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.500559020148453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8079243588281992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36958886407646074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.584290030209701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.419378857604629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4798878792027332, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.06450836480663, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5368147095819849, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955848461676339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3962873402812956, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7623789919991754, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9808130642262775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27462008239737123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1767359228566803, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05070738186819024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23420018541516563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5007116787084044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7617199096343105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5373976605051571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7278689856317893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4844527823873823, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7194037384582601, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6312114263472572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3362797282414007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5053035619287323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04790408880451702, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8084059746977158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7790387261372473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4459089205909226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.766444991957051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.187777445916975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5261697016696808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8949003858640744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3448221112378405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5724192616646753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2520324734133415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.17811186579766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.794430041945148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1603601412150006, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2464326899727517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27462008239737123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8509925920389634, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15356091040359213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2440220250373826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1293199860125835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7563744070114456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.187777445916975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8179096854510417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6677383706070563, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3448221112378405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5724192616646753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3100918969751738, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.17811186579766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.013716107346590789, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8746447678238928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2464326899727517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27462008239737123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4303191550149921, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7404795598868927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2769881985644412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49121321950387736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2947907286510216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.674982521504609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7347188606735255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5388176989839397, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6883472737108638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48189421684834777, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5144203869062625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8430122528392039, enabled: true}
species:
  - id: 0
    best_fitness: 3.1838956731370116
    last_improved: 18
    created: 0
    members: [10000, 10002, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10032, 10033, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10065, 10066, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10080, 10081, 10083, 10084, 10085, 10086, 10087, 10088, 10090, 10091, 10092, 10093, 10094, 10096, 10098, 10099]
    representative:
      id: 9902
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2440220250373826, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1723711129241436, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7563744070114456, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.713739615434669, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.34275197013994146, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.04332359485088749, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.3069100962829898, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.013716107346590789, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9767176077260635, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4081327900874048, enabled: true}
  - id: 148
    best_fitness: 4.639205675667548e-46
    last_improved: 92
    created: 92
    members: [10003, 10021, 10031, 10034, 10064, 10067, 10089, 10097]
    representative:
      id: 9948
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4523444058730581, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2249347548639012, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3979043727712983, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5261697016696808, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8949003858640744, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7958290039027902, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3177123704726647, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7493100909000916, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.5534570974867323, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.415572885479296, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.488700361020905, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4954571033188843, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.36957082478198644, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5409718924514151, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 158
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [10079, 10082]
    representative:
      id: 9945
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3701276089906735, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.0031878248058648806, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.766444991957051, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.500830970061272, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4486360220618646, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.06875401750349276, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.6575856609216177, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.584290030209701, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8876963927809242, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.4027638389660324, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.330721759974999, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.17811186579766, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.646441976253369, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.9107846814768448, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.17604691843147488, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9582233136725087, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.3017940602189015, enabled: true}
  - id: 162
    best_fitness: 3.2294139507249075e-162
    last_improved: 99
    created: 99
    members: [10020]
    representative:
      id: 9961
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.2905351199882291, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.32813720141989633, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8682135165217865, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2249347548639012, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2309773579634617, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6736233378329258, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.1503285052898073, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.21070044496970042, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6551760007268286, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.508938016399634, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8977053242192641, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4545430175529446, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.9042616530613494, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4651321323510498, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.287404980092491, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.812993858838092, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.21561754031166, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 163
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10001, 10035, 10044, 10095]
    representative:
      id: 10001
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.196022780775268, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5789442748765313, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.766444991957051, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8865949546792806, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.500559020148453, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8079243588281992, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.36958886407646074, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.112391970811664, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9367519427889271, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7887589771055161, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2134666446717115, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.3962873402812956, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5557485549285827, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.46399230431448346, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.27462008239737123, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
champion:
  fitness: 3.1838956731370116
  generation: 18
  genome:
    id: 1843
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
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
history:
  - [0, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 77, 4, 6, 20, 0]
  - [1, 1.7875020770774237e-47, 2.162424281837297e-49, 1.8135516390308005e-48, 0, 100, 5, 6, 20, 0]
  - [2, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940246e-48, 0, 200, 3, 6, 20, 0]
  - [3, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940246e-48, 0, 300, 7, 6, 20, 0]
  - [4, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 444, 8, 6, 20, 0]
  - [5, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 539, 12, 6, 20, 0]
  - [6, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 652, 12, 6, 20, 0]
  - [7, 1.7875020770774237e-47, 1.7875020770900042e-49, 1.7785421104939052e-48, 0, 718, 11, 6, 20, 0]
  - [8, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.778542110494025e-48, 0, 810, 7, 6, 20, 0]
  - [9, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.778542110494025e-48, 0, 915, 9, 6, 20, 0]
  - [10, 2.437182754478041e-28, 2.4371827545801446e-30, 2.4249662226375316e-29, 0, 1074, 9, 6, 20, 0]
  - [11, 1.8772107666275497e-27, 2.120929042075354e-29, 1.8810463737277926e-28, 0, 1114, 9, 6, 20, 0]
  - [12, 1.8772107666275497e-27, 1.8772107666275497e-29, 1.867801129595698e-28, 0, 1211, 10, 6, 20, 0]
  - [13, 1.8772107666275497e-27, 1.877210766627833e-29, 1.8678011295956935e-28, 0, 1330, 9, 6, 20, 0]
  - [14, 1.8772107666275497e-27, 1.877210766627833e-29, 1.8678011295956928e-28, 0, 1412, 9, 6, 20, 0]
  - [15, 1.8772107666275497e-27, 1.877215523925612e-29, 1.8678010817890464e-28, 0, 1511, 10, 6, 20, 0]
  - [16, 1.8304774118723695e-18, 1.8304774137495803e-20, 1.8213020287015762e-19, 0, 1625, 12, 6, 20, 0]
  - [17, 5.0599729327236984e-09, 5.0599729345541754e-11, 5.03460950014121e-10, 0, 1704, 10, 6, 20, 0]
  - [18, 3.1838956731370116, 0.03354604460290059, 0.3170772687351504, 0, 1843, 5, 6, 20.01, 0.01]
  - [19, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 1900, 1, 6, 20, 0]
  - [20, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 2000, 4, 6, 20, 0]
  - [21, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 2100, 1, 6, 20, 0]
  - [22, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 2200, 6, 6, 20.01, 0.01]
  - [23, 3.1838956731370116, 0.031859338112446366, 0.3167916347925049, 0, 2300, 5, 6, 20, 0]
  - [24, 3.1838956731370116, 0.04846199208327218, 0.35588745739149685, 0, 2400, 3, 6, 20.01, 0.01]
  - [25, 3.1838956731370116, 0.03203831042299488, 0.31677975753309734, 0, 2500, 4, 6, 20, 0]
  - [26, 3.1838956731370116, 0.0318389567317363, 0.31679361958290864, 0, 2600, 3, 6, 20, 0]
  - [27, 3.1838956731370116, 0.03183895674560388, 0.3167936195815146, 0, 2700, 6, 6, 20, 0]
  - [28, 3.1838956731370116, 0.03183895678795771, 0.3167936195772571, 0, 2800, 5, 6, 20, 0]
  - [29, 3.1838956731370116, 0.03183895674279338, 0.3167936195817963, 0, 2900, 4, 6, 20, 0]
  - [30, 3.1838956731370116, 0.031838978038635043, 0.3167936174415561, 0, 3000, 5, 6, 20, 0]
  - [31, 3.1838956731370116, 0.03183918842313013, 0.3167935963054331, 0, 3100, 8, 6, 20, 0]
  - [32, 3.1838956731370116, 0.0318389567313711, 0.31679361958294555, 0, 3200, 10, 6, 20, 0]
  - [33, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3300, 4, 6, 20, 0]
  - [34, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3400, 4, 6, 20, 0]
  - [35, 3.1838956731370116, 0.03183895673137327, 0.3167936195829451, 0, 3500, 7, 6, 20, 0]
  - [36, 3.1838956731370116, 0.03213711324534421, 0.31677754380186685, 0, 3600, 9, 6, 20, 0]
  - [37, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3700, 4, 6, 20, 0]
  - [38, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3800, 8, 6, 20, 0]
  - [39, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3900, 6, 6, 20, 0]
  - [40, 3.1838956731370116, 0.03183897333751006, 0.3167936179140079, 0, 4000, 3, 6, 20, 0]
  - [41, 3.1838956731370116, 0.03183895673186749, 0.31679361958289626, 0, 4100, 6, 6, 20, 0]
  - [42, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 4200, 4, 6, 20, 0]
  - [43, 3.1838956731370116, 0.03183911118032175, 0.3167936040639669, 0, 4300, 7, 6, 20, 0]
  - [44, 3.1838956731370116, 0.03183895673137017, 0.3167936195829458, 0, 4400, 5, 6, 20, 0]
  - [45, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 4500, 6, 6, 20, 0]
  - [46, 3.1838956731370116, 0.031895344723625325, 0.3167884152103303, 0, 4600, 3, 6, 20.01, 0.01]
  - [47, 3.1838956731370116, 0.031838956731835164, 0.31679361958289715, 0, 4700, 7, 6, 20, 0]
  - [48, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 4800, 5, 6, 20, 0]
  - [49, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 4900, 6, 6, 20, 0]
  - [50, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 5000, 6, 6, 20, 0]
  - [51, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 5100, 6, 6, 20, 0]
  - [52, 3.1838956731370116, 0.03183938644961623, 0.3167935764234861, 0, 5200, 3, 6, 20, 0]
  - [53, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 5300, 1, 6, 20, 0]
  - [54, 3.1838956731370116, 0.03183895673137307, 0.3167936195829451, 0, 5400, 1, 6, 20, 0]
  - [55, 3.1838956731370116, 0.031838956731370154, 0.3167936195829458, 0, 5500, 2, 6, 20, 0]
  - [56, 3.1838956731370116, 0.03898102310931661, 0.32396352124951994, 0, 5600, 2, 6, 20, 0]
  - [57, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 5700, 3, 6, 20, 0]
  - [58, 3.1838956731370116, 0.03183895673138054, 0.3167936195829437, 0, 5800, 6, 6, 20, 0]
  - [59, 3.1838956731370116, 0.0318390821838818, 0.3167936069769527, 0, 5900, 5, 6, 20, 0]
  - [60, 3.1838956731370116, 0.031838956731370154, 0.3167936195829458, 0, 6000, 7, 6, 20, 0]
  - [61, 3.1838956731370116, 0.03329717874348213, 0.3169792668386869, 0, 6100, 3, 6, 20.01, 0.01]
  - [62, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 6200, 6, 6, 20, 0]
  - [63, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 6300, 8, 6, 20, 0]
  - [64, 3.1838956731370116, 0.03189897465023905, 0.31678815035529406, 0, 6400, 5, 6, 20, 0]
  - [65, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 6500, 7, 6, 20, 0]
  - [66, 3.1838956731370116, 0.03183898009249636, 0.3167936172351501, 0, 6600, 8, 6, 20, 0]
  - [67, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 6700, 8, 6, 20, 0]
  - [68, 3.1838956731370116, 0.031838956731673494, 0.31679361958291563, 0, 6800, 3, 6, 20, 0]
  - [69, 3.1838956731370116, 0.031838956731382484, 0.3167936195829433, 0, 6900, 1, 6, 20, 0]
  - [70, 3.1838956731370116, 0.031838956731378494, 0.3167936195829441, 0, 7000, 1, 6, 20, 0]
  - [71, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 7100, 5, 6, 20, 0]
  - [72, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 7200, 5, 6, 20, 0]
  - [73, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 7300, 4, 6, 20, 0]
  - [74, 3.1838956731370116, 0.03183895674260975, 0.3167936195818164, 0, 7400, 5, 6, 20, 0]
  - [75, 3.1838956731370116, 0.03183895674616812, 0.3167936195814572, 0, 7500, 2, 6, 20, 0]
  - [76, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 7600, 2, 6, 20, 0]
  - [77, 3.1838956731370116, 0.03183960272793668, 0.3167935547218959, 0, 7700, 6, 6, 20, 0]
  - [78, 3.1838956731370116, 0.03184143901316808, 0.3167933706945914, 0, 7800, 4, 6, 20.02, 0.02]
  - [79, 3.1838956731370116, 0.03262227392152147, 0.31681076749445364, 0, 7900, 5, 6, 20, 0]
  - [80, 3.1838956731370116, 0.03262227392146472, 0.3168107674944597, 0, 8000, 6, 6, 20, 0]
  - [81, 3.1838956731370116, 0.032931576277726714, 0.31678881766075967, 0, 8100, 6, 6, 20.01, 0.01]
  - [82, 3.1838956731370116, 0.03190808543137479, 0.3167873459295998, 0, 8200, 7, 6, 20, 0]
  - [83, 3.1838956731370116, 0.03183895673145373, 0.3167936195829374, 0, 8300, 7, 6, 20, 0]
  - [84, 3.1838956731370116, 0.039580787780090415, 0.32526738629732643, 0, 8400, 2, 6, 20, 0]
  - [85, 3.1838956731370116, 0.03455356435942404, 0.3176710022233891, 0, 8500, 5, 6, 20, 0]
  - [86, 3.1838956731370116, 0.03183895674560388, 0.3167936195815146, 0, 8600, 6, 6, 20, 0]
  - [87, 3.1838956731370116, 0.03698062289332792, 0.3203873018656168, 0, 8700, 4, 6, 20, 0]
  - [88, 3.1838956731370116, 0.06367791346274024, 0.4457453942391824, 0, 8800, 2, 6, 20, 0]
  - [89, 3.1838956731370116, 0.031838956742253496, 0.3167936195818516, 0, 8900, 2, 6, 20.01, 0.01]
  - [90, 3.1838956731370116, 0.03183895673178574, 0.31679361958290425, 0, 9000, 2, 6, 20, 0]
  - [91, 3.1838956731370116, 0.03183896951573205, 0.31679361829809394, 0, 9100, 1, 6, 20, 0]
  - [92, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 9200, 4, 6, 20, 0]
  - [93, 3.1838956731370116, 0.03183895673137013, 0.3167936195829458, 0, 9300, 3, 6, 20, 0]
  - [94, 3.1838956731370116, 0.031904581019488516, 0.31678769695001613, 0, 9400, 5, 6, 20, 0]
  - [95, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 9500, 5, 6, 20, 0]
  - [96, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 9600, 6, 6, 20, 0]
  - [97, 3.1838956731370116, 0.031838965984472264, 0.3167936186529862, 0, 9700, 5, 6, 20, 0]
  - [98, 3.1838956731370116, 0.06374353775085864, 0.4457364974939075, 0, 9800, 4, 6, 20, 0]
  - [99, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 9900, 6, 6, 20, 0]
# checksum fnv1a64 8b3c01443470a92c
