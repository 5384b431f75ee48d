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

rng: 7471358261417071286 1339211485604385773 17114140290019602954 14695208005988428159 3776938531129202408 6970933844542356811 12611299135874545724 10226636149530829993 16853177813894767312 12367416909189593758 120406791438642123 5704753317414385727 2568243020254698533 5677803395376090022 9915521635793230851 2087450238118768316 3889439891122393703 3170690960959533119 3765840163039858533 13126687481825446544 7400726250773857262 15189666450057197253 17327081216341912091 16519136450198821787 13492568390294454382 10495907975792717478 16822359312471562209 4889712543741414167 17273441884295242565 17284266234750791162 10765769321287791716 2611518130205365694 10575995125959365481 12715059332317289120 7824187401367169709 11548894079853154002 586679578412967393 18195284547982555339 324856045525903373 10864895661690123597 1060504650750229948 4363822742144556567 14769907163786856527 13733487719775521490 8185521167805521251 14317123946542887044 2993665205197053568 9310217252107424232 11637014808813466845 12665659554231612058 15421292269203330173 16825399940304853042 13291136172076999245 1608295977092454411 3344119172836261727 7975232324666814953 4086740132522073259 14397754536199835701 2775600901197227312 9423530008287695874 9256278615841493692 7860560742169752477 17373952449711536025 3915266818513647981 8474555648911791464 2442275060005488529 5506658218046756807 16866860605394457626 380006708248558879 5945759015296586422 3351194504602693319 1287568310780215149 2668821107755494282 16666149384454586705 978159398868445603 7425798030724117427 18096141322734033878 11141919496915497067 3570447379459483949 956885819257343946 1830560634937032262 8279568110777772741 6672618244102723892 420139379569146358 11629757473337909933 13601125688140134887 14234581048267722287 16761682056635244715 16779019338251499689 3340666390808356592 16322096153621741713 10250481557715655187 13078717659564364874 14655241449136503790 920472708574473964 8823728138808371640 14102734705982186149 1170988742261342939 7597796602193042643 15005980350789480284 8849751243917560484 9133445110886944449 12085242630996532902 18446348981714930110 4643739779753649983 2772954211799152073 10064404234543125388 13883328240412347903 10106627426438425635 2342822589511712081 190699153288684498 12089021374739525478 2092528195765324193 15575100642534596649 10025070496377754398 15055457010089862027 11809876945667020667 10668868995114113085 93229706013637926 17107266904144155812 3176375717994228629 15173615761729069421 17505780152706518149 14436372310098025318 1667729473450114973 871639917203589535 7905834746296144066 8276558536593594606 2961227396278324178 12849069564851363402 9734598125408262132 12472218925206725568 16263638759906744988 5296187423599568944 17263694178664068749 17697228624645919680 16995246623090245025 12145568283229201125 7598544796685932519 2921311135210628818 4916615290103889711 10680855761069823432 13744592546493532575 486037400730109926 18363522878470218187 15273814564331976400 8706960857913930740 641908620943008747 13657663256022761286 2949133349400477562 12730897059415317823 13993679186951052173 11693885649374618723 5029924063130573516 6300033803802831454 15552767608565000555 7354501878796503263 18160641116605064954 10625392051556125239 430706358204382181 16039830690003829684 12533549780044810948 7030941222858740371 1965582184043857686 2838265712851175583 4934526945595226112 12319313744656790589 13192956534417361390 17565805248179442131 12009688868020877861 16471636833210864983 13308405844285255789 11502680092666994184 14459513545758779025 12213021978496658724 5845055581913219371 4680097526607985536 6172389329644273330 3752358617232104662 10417978675941241249 8397243139982119309 11653218445052438793 4614330532762437166 8977964944086921606 7964539495354091046 18278862364070392953 9303157390677454847 2419051647414668430 2581285465800184110 15794692557546809649 9926830848151690134 10178255895122406639 5328125044993484001 6297608718342035499 9462302677997998236 3532175017776799278 11073124158669180263 6296403742943259185 430525309038526443 5841008333046543907 17395879197023714330 12789686059580030449 16468479382756779214 8982173771921329036 14977636155548371566 9674988386284874826 12677264865870591487 16124597317815826344 1088823977638988516 14596302177745965611 15677007621056479550 4480384178703257046 17314413490571589200 4914441213693441530 16406449893369116223 17111419513636177203 14918283775706692471 8590814359091862995 2286712933847704236 15512707227681914524 17196813280350222540 1964710669016386205 1386851163772579164 4699789337264490749 10501390261264397476 12153066137516898549 2048727566227356708 10644564623492551109 10891522199374045090 2573185631322595145 1619259771732408152 6147351456029951566 14677981360968630853 892090374191058667 1970113418765131826 10125021531464367594 613159412495585626 11826935579853392379 11981743903767685029 14632173169638148304 13512534339107031009 12109602922629599802 4677133785109545762 13294033567898427245 11930454902906099619 2048605548546105088 4616676238851938249 9867931940084523885 8996704153761911986 7911940671895933485 11144991490412860896 3815918006436945766 14568869038204889611 7227808952927230762 3490695556572708634 548349247600471216 7138026512533371859 17037694064154747459 11622663222588522536 3757291836350856492 5473412004411207866 8477294163437058934 14101622020493612433 8407340055324200358 13513479935975447188 12414701773019072623 9046404695344048117 13617981196597549833 15580127589877760457 869246317275396417 16340240031546405996 17318372121995523545 12481140071038150256 11030196474501042996 16313099209352050905 13889094309278592650 3449569316686604708 5823893606831854424 11160703482472667830 16654712663326544907 4535985792070187756 18139593435291798914 12267209144319770208 9618744438686108249 7631696897685732375 16757198766862642182 5220032771170219986 2595102174885337709 16959874650078729036 9671202537970986104 12698231231603158717 2728837248465571999 12909880448462352152 15866249215675973347 6394811188635587721 2910379994569411172 3277650585060313919 5975171465668137018 17325370077230274618 9739437860134266200 14934436473259718441 5374740074812736175 130266707633778134 12979757158652453823 10674770329598460497 18035526725979845859 2939286448046754821 6775637915795592716 4349999955054257926 3727732825554381975 16322466821081127821 16950652903399292976 133
next_genome_id: 10100
next_species_id: 38
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [1, 5, 1], [1, 6, 6], [1, 8, 12], [1, 12, 20], [2, 5, 2], [2, 6, 7], [2, 10, 16], [3, 5, 3], [3, 6, 8], [3, 11, 18], [4, 5, 4], [4, 6, 9], [4, 9, 14], [7, 6, 11], [8, 5, 13], [9, 5, 15], [10, 6, 17], [11, 5, 19], [12, 6, 21]]
  splits: [[0, 6, 7], [1, 5, 8], [1, 6, 12], [2, 6, 10], [3, 5, 11], [4, 5, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6158820156060107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5964171939205978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8986590696498955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.018220207378413067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0751697927535788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056613874583481265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.050635905833418, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5166673065457497, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5627501981738965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9244000167996336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8986564556053173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.03215566700653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7133678861248052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.031400224855625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6707901343636715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.79043246956637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.189501443586252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.60006095457452, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5627501981738965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9244000167996336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6160398416082593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.9658841947316366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5744611173260648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2761541587774952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1689606307229807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.034482530979528, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2870928173815543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6231295156121894, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4022140008460186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3284773553489475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9045945977099581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.813951880391294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8146182057878812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8061428728542386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06925737577442362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8802262330482795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.002094576347796584, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37202297215990776, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5056977161535612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.628446419325348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9045945977099581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.521072605434708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6999836594051249, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8061428728542386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30334237217692284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6141718539155392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6101886419548885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07818491675286465, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5627501981738965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5213583174251333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.050834422552155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1609088154034626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5207592699053072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.110073629235519, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26404102724694795, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.79043246956637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9358075210359833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8907728027767271, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4050297753240958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5858439556741049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.168827670378785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.813951880391294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9532908542957013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8061428728542386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6049723431251213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6714316378310503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6378704394157283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9516856426263268, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5056977161535612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.628446419325348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7045633331954294, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.121234914821208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9532908542957013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07975721202316455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6049723431251213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1883811029379414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.002094576347796584, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37202297215990776, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5308460021313883, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5858439556741049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0098066328303061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.813951880391294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2045498137643156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0751697927535788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6049723431251213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6092026396676091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1572290155944784, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5627501981738965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26350961224387565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5157855390320972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1609088154034626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7133678861248052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.85702262267605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2535808108207498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.7986785260279206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9542268078521206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8907728027767271, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9604885528801417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7018367813548043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5964171939205978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.681433680499358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.987994961022872, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.706362520631521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6570861841170788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.050635905833418, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2870928173815543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6231295156121894, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5627501981738965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6158820156060107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30375167445726386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.194599325540239, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.018220207378413067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.110073629235519, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056613874583481265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.79043246956637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9542268078521206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5166673065457497, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5056977161535612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5858439556741049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.168827670378785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.813951880391294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9532908542957013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8061428728542386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20230454028836353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6714316378310503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25664308440411215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9516856426263268, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7021415146885459, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3875119475361957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5964171939205978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.681433680499358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6405627013574178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2218661007669283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056613874583481265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.034482530979528, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2870928173815543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6231295156121894, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1603959819447205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9244000167996336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8986564556053173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.03215566700653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7966934015908997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6586665391898091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6707901343636715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.313154725672483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9542268078521206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0759093042459933, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5627501981738965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9244000167996336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8986564556053173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.555105099403742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7133678861248052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.110073629235519, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6724275155747574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.193862719845981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9542268078521206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8907728027767271, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1055697933858863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.068035835130028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.572454165113222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35775412628579645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.462063522707741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4960232007309635, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0588615244715625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14765833737786282, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.327762917804032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6998026966413313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0495541590125797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.342299804917795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3216608524198312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.397333895272604, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.449750713446257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.255422863772223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.572454165113222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4175944442547884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3434079967980316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5923461030510269, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.196895529136666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.572454165113222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07056332038668528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.010834960367336, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0821824220213312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5233412271094458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0541151670868092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.350749210956226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.493142498955204, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9000332506511717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6334085627722609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.146195904177222, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.719501387207025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.340676207969226, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5609852190848073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1055697933858863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.255422863772223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.739560156769599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.572454165113222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7510042423627702, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5555978642570125, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.591207961783925, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9428840682641975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1527995562658706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41292654717374133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9741488845689118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47047806267340575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21518370218447536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.462063522707741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5995828990564667, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3085371107624497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.572454165113222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12044941214651851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.637179643988975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.449750713446257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1055697933858863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.255422863772223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.741176969983698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.705991178677527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36907421859395817, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6105924362863204, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.201423235946117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6256600176537277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.771179238645936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4960232007309635, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3085371107624497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.081762287081054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.572454165113222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12044941214651851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3960039757619907, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9605787333390756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.238948152924801, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3085371107624497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3707382373595074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.663100363834505, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9968026026818446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22480611801921702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8366241688491377, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1055697933858863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.068035835130028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.902952142713703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8997878301838076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35775412628579645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.342299804917795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.098785158758627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8296341873486184, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37624711734944605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4483692038345448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.186850680850657, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8997878301838076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3482881760339553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.332798993328323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07056332038668528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8296341873486184, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.2487645982150966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9015289808925149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07590431263514003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5231800954930642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2474106824306905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.201423235946117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.572454165113222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35775412628579645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.845787007724789, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.462063522707741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0143988286193935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.663100363834505, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9968026026818446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3482881760339553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.342299804917795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2186507648897535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5233412271094458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8732101068775628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.350749210956226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.493142498955204, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9000332506511717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6334085627722609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.146195904177222, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.719501387207025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.340676207969226, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1055697933858863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.964593788180224, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6256600176537277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5320243830223133, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6068557190750232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0138036637752401, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3703796027272777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.69275176605554, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5590273163136615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.648486585568613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29479296085473133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3353816577674227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1055697933858863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5031979280723655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.572454165113222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.155352654214463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.462063522707741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1883743718858641, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2298083553665977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.196895529136666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6689047690251937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07056332038668528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1303079925541872, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9902484582139377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47340455106814217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0920430001332795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.201423235946117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.111913884839661, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.493142498955204, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3289814054904279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6334085627722609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.146195904177222, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2914710051401146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.940683805596121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.068035835130028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.175587020783474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.572454165113222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4186464638239662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2493520933121452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07056332038668528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4960232007309635, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02049751556214585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.255422863772223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.551856513912906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.572454165113222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02065237843304265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.9758237417841205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21412737666107026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9994391524341832, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1055697933858863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.164969536307768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5988252479843128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2129668161019751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9218970367378505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.045471869823343, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.201423235946117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.8983157091056375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6256600176537277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.771179238645936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.353640810814772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0335783594480055, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.663100363834505, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9968026026818446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.849049467037372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38958739570781775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.841635186510283, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2758583699117594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4187363135931714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2947690822055713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4760918227738573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0424158880225605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.462063522707741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.377997193505405, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7478748720111306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8231572691214417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1198585594545698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16024047853475398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4613892566058637, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.461644292947486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.130112135865908, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1527995562658706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.572454165113222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47047806267340575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.462063522707741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6649480524314262, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.056432196704309, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3498644668930484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.628008243770569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3482881760339553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.719501387207025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8296341873486184, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3696927951153203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.1128039778049255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9769310100778602, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0248487340707884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3621146258862093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.01727145961042842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46639671906030733, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.327929579597394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2575387024372058, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.852825485899908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15679452199608612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.285069172871556, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.883870895600905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.352523029650271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4709404882601935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.448500881237016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8849022777898181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6477297268746436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2839033414940837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1758616524268236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0649211432231085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1743811997914473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1397332977027516, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8173763130465768, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9557358178114052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7206352661223616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2077397932693911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32072517034773323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03529405831321397, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02293906944181048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15340793000357578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1770322224562921, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06282598127851174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7697279521748308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.365416415839632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.644569791296694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.058677210119743174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6468999258847884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2317217796445574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3038498259705837, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9114299400866384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13837587322658698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5840578271624612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5185828179197953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4453695446803625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.976337269948408, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0732587842616702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9935551672771773, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6795797613369348, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.753356905114278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48296417115075774, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2080633790052482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12059186694511514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.247464864225602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8394275266344748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9709293186183867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4912630575433875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4255308928907433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.237655958816105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3239647574046662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0460437275412735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8498451847972088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1072958801188133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6995789985562415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.651564961997125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.745044244549497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7786973513869859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5408798145968192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7193910169372417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2884925475441926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8316955793604957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.017825026313460654, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3943111520841502, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.750702068410032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20601684539598453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5914817373748642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4718313382351069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.724324786701108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3078117133362903, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6859455153065188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.27977147367458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2249347129455983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2855722214405558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39722130001692957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1463101673808485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5317920779621175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0430451517179113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8344109144827001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9599445241879194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3068501347289017, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6087524320969093, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8037292755885355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.248540870498726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11358861917806817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22034371546124903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.338073731390998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5117574903438895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9332894932556416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8343506444149361, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33414110870046265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9749543364423316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17376734989643358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.283930519483223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24393531451168712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6399546708577795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.78965623514288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20862241097173798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4811065433702813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40428542718581184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.553914571460521, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1272489242837294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15126953270946253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.093389414665561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5706263336300565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19454887892518688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9841624897940203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9784155869776134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5132257756381824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4720529029269978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066880158235908, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.181046460505546, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23976734665621335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.51304944941598, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.032665170224005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12871149910906532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3880744325972717, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49990580812663277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8862791442103943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4365435697838833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5054301324034762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4288009722622155, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6051209655572372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4470004206405045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1170484531485858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6485449930486682, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.021548941165239643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5498778584993251, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1606984954771518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9394019467012606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5942207378204514, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3570299079805281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33840005415592544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24804974983256947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.477774612098499, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5250278659883038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.443416918729124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.250989877638119, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08923354469076095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.741864405038411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4306737544805115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0980657859694537, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.501175433089849, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12233592788050673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6970547225547978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35776203339661994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7426300961928196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0033095383175925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795643728908535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 3
    created: 0
    members: [10000, 10003, 10004, 10006, 10007, 10008, 10012, 10014, 10016, 10018, 10019, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9996
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.0296054337207012, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.7716126395395135, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.572454165113222, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.05632674697316073, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6745805164413827, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.833310185663988, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3822254046457704, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.001922212780432, enabled: true}
  - id: 35
    best_fitness: 10
    last_improved: 98
    created: 97
    members: [10001, 10009, 10010, 10011, 10015, 10017, 10020, 10033, 10064, 10091]
    representative:
      id: 9944
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1193678923475812, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.130112135865908, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.1527995562658706, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 6.380758638828811, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.572454165113222, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.03851821938273814, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.47047806267340575, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -5.879703506832144, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.462063522707741, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6649480524314262, enabled: true}
  - id: 37
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10002, 10005, 10013]
    representative:
      id: 10002
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5627501981738965, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9244000167996336, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.6160398416082593, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.9658841947316366, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5744611173260648, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2761541587774952, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1689606307229807, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -4.034482530979528, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2870928173815543, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6231295156121894, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 387
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5738643730450526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48261088555400156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7849141912145041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1750745727543976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.083738429665884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2075730418601549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6367293855973416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1275425936612231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9692393327004876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.418073582395841, enabled: true}
history:
  - [0, 3.1840072001055435, 0.05752660440282529, 0.34786705575813764, 0, 45, 1, 6, 10, 0]
  - [1, 6.647480618999126, 0.2677830917958379, 1.0713938699307177, 0, 110, 1, 6, 10, 0]
  - [2, 6.647480618999126, 0.39134948876762665, 1.1503284611328606, 0, 200, 1, 6, 10, 0]
  - [3, 10, 1.065996675866266, 2.0815229319360844, 0, 387, 1, 6, 10, 0]
  - [4, 10, 1.5625787921854113, 2.3866964992941644, 0, 400, 1, 6, 10, 0]
  - [5, 10, 2.0501465284518225, 2.8963580656851162, 0, 500, 1, 6, 10, 0]
  - [6, 10, 1.756730843946247, 2.6871030963456977, 0, 600, 1, 6, 10, 0]
  - [7, 10, 1.8191837335306043, 2.5164994873199475, 0, 700, 2, 6, 10, 0]
  - [8, 10, 2.134628567969429, 2.4881388083793223, 0, 800, 1, 6, 10, 0]
  - [9, 10, 2.449755527917377, 2.6996165479761336, 0, 900, 2, 6, 10, 0]
  - [10, 10, 2.141139625919786, 2.6941379538396855, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 1.88131171652794, 2.6111701916222776, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 1.9343447273070262, 2.6268604612346023, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 1.8398710201195831, 2.2030159634106843, 0, 1300, 2, 6, 10, 0]
  - [14, 10, 2.422515402137516, 2.1923098134438606, 0, 1400, 2, 6, 10, 0]
  - [15, 10, 2.324472329462725, 2.5989684765849015, 0, 1500, 4, 6, 10, 0]
  - [16, 10, 2.358420779249462, 2.572016559455034, 0, 1612, 2, 6, 10, 0]
  - [17, 10, 2.196318540519666, 2.785927987274758, 0, 1700, 3, 6, 10, 0]
  - [18, 10, 1.900530255038581, 2.1819208923781233, 0, 1800, 2, 6, 10, 0]
  - [19, 10, 2.4904565776186613, 2.8456210188224413, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 2.0689422636416936, 2.7128415673910973, 0, 2000, 2, 6, 10, 0]
  - [21, 10, 2.3719006566115164, 3.047492950947493, 0, 2100, 2, 6, 10, 0]
  - [22, 10, 2.609617130447642, 2.994720891744355, 0, 2200, 2, 6, 10, 0]
  - [23, 10, 2.771404916704691, 3.0555823636543624, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 2.409734785671505, 2.9252735503444285, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 2.484914385399617, 3.1479104685715953, 0, 2500, 2, 6, 10, 0]
  - [26, 10, 2.415697851488139, 3.04166592637361, 0, 2600, 3, 6, 10, 0]
  - [27, 10, 2.830847772651036, 3.0680366753004242, 0, 2700, 2, 6, 10, 0]
  - [28, 10, 2.7954788459588484, 3.276329711960679, 0, 2800, 3, 6, 10, 0]
  - [29, 10, 2.964627457405357, 3.2750502249245677, 0, 2900, 3, 6, 10, 0]
  - [30, 10, 2.8826860574903113, 3.2941385260019818, 0, 3000, 4, 6, 10, 0]
  - [31, 10, 3.087622989939865, 3.4004719153713476, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 2.5793791341184256, 2.804975757484793, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 2.026876020788465, 2.8573180077073967, 0, 3300, 4, 6, 10, 0]
  - [34, 10, 1.9274264328542374, 2.569612341416535, 0, 3400, 5, 6, 10, 0]
  - [35, 10, 2.1463071614912623, 2.8205803324646492, 0, 3500, 4, 6, 10, 0]
  - [36, 10, 2.8103147150338255, 3.1694814798828093, 0, 3600, 3, 6, 10, 0]
  - [37, 10, 3.512168789927378, 3.4672436556077293, 0, 3700, 3, 6, 10, 0]
  - [38, 10, 2.9051235494479526, 3.814897015197278, 0, 3800, 3, 6, 10, 0]
  - [39, 10, 3.3429788475794378, 3.7437925142390904, 0, 3900, 3, 6, 10, 0]
  - [40, 10, 3.0004769380278766, 3.543627576289156, 0, 4000, 3, 6, 10.01, 0.01]
  - [41, 10, 3.075871703883706, 3.2976966830575902, 0, 4100, 3, 6, 10, 0]
  - [42, 10, 2.835252872301624, 3.297779823277502, 0, 4200, 2, 6, 10.01, 0.01]
  - [43, 10, 2.484433549872289, 2.9243752579764375, 0, 4300, 2, 6, 10, 0]
  - [44, 10, 3.2278144749453155, 3.4588590774373715, 0, 4400, 3, 6, 10, 0]
  - [45, 10, 2.8081976319760606, 3.06410218521667, 0, 4500, 2, 6, 10, 0]
  - [46, 10, 2.535502133994231, 3.062891013040572, 0, 4600, 3, 6, 10.01, 0.01]
  - [47, 10, 4.0116632764507205, 3.7447570023779333, 0, 4700, 2, 6, 10, 0]
  - [48, 10, 3.4601631531272607, 3.717643567690219, 0, 4800, 2, 6, 10, 0]
  - [49, 10, 3.330338783696537, 3.313527601540418, 0, 4900, 2, 6, 10, 0]
  - [50, 10, 2.9707825999773125, 3.397393406052181, 0, 5000, 2, 6, 10, 0]
  - [51, 10, 3.031469386426623, 3.481707058528534, 0, 5100, 4, 6, 10, 0]
  - [52, 10, 3.3049965902809606, 3.257173919647694, 0, 5200, 3, 6, 10, 0]
  - [53, 10, 2.5861374964736474, 3.2748859166830138, 0, 5300, 3, 6, 10, 0]
  - [54, 10, 2.0599612055670975, 3.00112691879272, 0, 5400, 3, 6, 10.01, 0.01]
  - [55, 10, 1.8813592021757068, 2.755837630822698, 0, 5500, 3, 6, 10, 0]
  - [56, 10, 2.508055452455418, 3.40205222372753, 0, 5600, 3, 6, 10, 0]
  - [57, 10, 2.4861630223420916, 3.4142951373035384, 0, 5700, 3, 6, 10, 0]
  - [58, 10, 2.4944285536597732, 3.2325710656504936, 0, 5800, 4, 6, 10, 0]
  - [59, 10, 2.705843083516365, 3.2989978526261905, 0, 5900, 3, 6, 10, 0]
  - [60, 10, 2.673519365783956, 3.0084304964472777, 0, 6000, 4, 6, 10, 0]
  - [61, 10, 2.6962620930119874, 3.062792110238787, 0, 6100, 3, 6, 10, 0]
  - [62, 10, 3.452170052031608, 3.4585648039508947, 0, 6200, 3, 6, 10, 0]
  - [63, 10, 2.4255412559267513, 2.6859765431950957, 0, 6300, 3, 6, 10, 0]
  - [64, 10, 2.705597725177495, 3.291207003959305, 0, 6400, 5, 6, 10, 0]
  - [65, 10, 2.134781969344349, 2.810509285917496, 0, 6500, 2, 6, 10.01, 0.01]
  - [66, 10, 2.10599243815482, 2.7716225725260726, 0, 6600, 3, 6, 10.06, 0.08]
  - [67, 10, 2.7266733537762344, 3.741895058287377, 0, 6700, 2, 6, 10, 0]
  - [68, 10, 3.9663167303794746, 3.8214807564112636, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 2.9329528787222796, 3.8747012377844534, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 3.6159537062339924, 3.9481594822537858, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 3.3346532448460158, 3.837252753538933, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 3.3514240617758833, 3.7797413847264183, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 3.320863365063269, 3.916766750206287, 0, 7300, 1, 6, 10, 0]
  - [74, 10, 3.5199863574159997, 4.068638737572933, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 3.1574034891567537, 3.9978431836784067, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 3.7497819765162266, 4.038954481431975, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 3.32822259354043, 4.09020554142682, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 3.4593991414267564, 4.3136971218512965, 0, 7800, 1, 6, 10, 0]
  - [79, 10, 3.835008309885095, 4.194886458996322, 0, 7900, 1, 6, 10, 0]
  - [80, 10, 4.396451274027908, 4.602705588030208, 0, 8000, 2, 6, 10, 0]
  - [81, 10, 4.465649175547945, 4.429718856868608, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 4.212942970850387, 4.349145874301821, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 4.32212605924136, 4.386123780521244, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 4.2760084982429785, 4.390260881124049, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 4.029007727632866, 4.46743966805771, 0, 8500, 2, 6, 10, 0]
  - [86, 10, 4.329456067985751, 4.509401900668236, 0, 8600, 1, 6, 10, 0]
  - [87, 10, 4.580007168901852, 4.54813687364915, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 4.707078999865826, 4.566563747267138, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 3.874391637772777, 4.471532952919333, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 3.7561265715286147, 4.244208203478698, 0, 9000, 2, 6, 10, 0]
  - [91, 10, 4.761944074428491, 4.381597338473043, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 4.557811281197663, 4.577932534536704, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 5.100706164567178, 4.469446850566477, 0, 9300, 2, 6, 10, 0]
  - [94, 10, 4.730791654473709, 4.497168925855307, 0, 9400, 2, 6, 10, 0]
  - [95, 10, 5.014138115414327, 4.541096733738214, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 4.283247678245048, 4.229585526464087, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 4.286944266469502, 4.191507507866549, 0, 9700, 3, 6, 10, 0]
  - [98, 10, 3.33025741786627, 4.194469383521696, 0, 9800, 3, 6, 10, 0]
  - [99, 10, 5.4938504152358885, 4.515060136212059, 0, 9900, 3, 6, 10.01, 0.01]
# checksum 37d227831214a2a4
