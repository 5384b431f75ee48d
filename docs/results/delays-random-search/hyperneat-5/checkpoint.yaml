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
  selection: random_search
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

rng: 2928276730771033086 2191620185703642795 3175809862807907650 18227235802956372673 13693624629237111224 15635368759930535459 10266514496842276315 9559167645386007909 7638188959091879068 2579965060500171245 17778370640853195055 15794883823991608056 1566020492504363958 16042572002262140956 15400326305250644649 1656277912425312509 521239808891037262 9964121548231493340 9787602687015838719 10203259189103810151 7247826237202802858 11150411149063378319 10101674228471333877 4483591922927786135 127155085460696695 6269236038531602955 9221274481494284199 11491619161031076790 12696034488255866553 4741854631760791416 7420413355912349658 3758608260658265863 145972252632105918 8396719687244340159 7509554998725967614 9880070497422544371 7796098902484766691 13402562665098204087 13343512004419603858 16995649961254046831 10490041852583242157 18372473613481017668 16013015345869310268 3835860260635127490 894027770016861038 13645225270736274095 9212006063380607846 13864431870356246226 17460590758369701398 6157435905185365723 4851204780027030895 9481771733669116343 17919162046089364934 9585998890783268086 8589391882461715541 6755875206519298295 7730419953578188884 1912990793251996548 3522654310894292600 17011785876811869178 2076415298550050523 6420766433797515389 18139458377383731083 16664003431657350114 1811404049142101927 4924760228491770028 13499575235975160774 11224543060393454805 10036112258370461201 6230682386951112057 4026539504194628496 2074125417911656998 10426243699164139028 14154743215265207216 2851843701146948779 9033186847475381661 10032263675902829829 11242990919526119378 7654674576982234041 7258371912746689150 3009078072960275068 10558159502076580817 10399556238644254184 6169195994556695432 1624527793053527978 3171537289987753255 4914860916940823626 12722860018965063174 13343078703177222237 17319713518710197035 3698077323066111712 12414054518343592472 12520646034234878389 7555915913321030333 11698080920512638995 11725253447900267561 562991442976353527 17775946879029021788 12737170850016105839 2768997922755237999 4795827483076248132 9707198169995029068 15425037994111307372 9291693741547313061 11273791142718223361 4891659357548438381 16575855527006085230 6591203816004159879 13263232599717219115 17411680073230976713 13501962059922647409 10367352258287286839 5811720016969053830 8189455842679639724 3376777145269432712 14129155344601238755 11525778454557421095 12459048533361389582 13127463093771086637 16935017941553001458 10066971420105289736 8679506965542339040 15191975457341652118 3793247960518037874 5307138681128176248 10147725504844016431 2904868972822985687 18196043022749027979 1670378108321792125 16848867629898599037 16645620577031558826 12796381321743551762 12629628311929849858 2085839973480998291 11723385321166605931 6542281197537698521 1723609172922517134 1134065597104811189 16249631715025736719 4436270359320490945 9197109531938591948 5188082564534921248 7591161899994595567 3518555544066197616 15223494188842249825 4086369006387781756 8481531317898210608 8939156254705126958 5623744797038357018 9400629052763249288 6854581968756132627 6734957041145693376 8462125520486036616 3210717316859777559 16802035207231420591 6382277257152920560 14933770869178094098 14975179192038410686 10741997678188408154 12251238684232378439 15220727771513243006 4962348940496268556 4210239597593707496 14970543934331845770 2544940019474188256 2435370850326252738 1349260300061331606 8176840005443659661 15779404401388191183 13730662701596031152 11986930511555308072 18381929462911291646 9042839299682918745 14595734020874675951 5309027544223082425 7283914081588665275 17003310888557835319 17696104688150826240 14872565168601548290 7563073010948601993 11972446562918281245 3777814921485689891 1833933192976242390 15951036897558154852 15600767677644231986 11898496719192745115 9626265362605115602 6309535209761479714 81686555209201851 10646640749527243656 11526892855739823393 17717399138997019929 7696623404378901788 3557942744267907826 4420679922798188820 3625818510315747953 15088639491409669290 16985745901159203705 4823798782430264185 11279236493384212752 7782582671637162919 830059813081216042 3804503558264756585 2606117647698440818 12644218723795305863 7464624996290180765 3518134863446959173 8819663858523752944 11334123645221645820 17476068705961035823 10864587494099914365 17117440719695934533 11918840725643263029 9589624538211778438 8906524202718147851 5547715704232042364 14364818744005239156 15127816136174869770 11249043309358829678 6701718252841902196 5763920134778574208 17743683064949525486 13549041542694972677 6594376901028682510 10928811640218019868 1316317813775355056 15420079884577058749 13169479371727059953 206604770198997236 12865171877685107073 12247096642054189103 8804712566032587754 9616456502518737157 10470033587954448107 13198843378070025194 5327768842936596902 9980070599382768957 7321376779600931304 962312510117893247 17501502677826010035 4591570152725669097 5591419726239728109 6372580547524407956 9322319940616976690 9662532561271081445 5828804793128508748 1569434845334359680 17519415238349339518 5402443966936153652 14782220042056855314 10302908182565362638 16572866635884966762 12945867972653520128 13414150484462356581 14503416224333529193 15540934663162171589 4028536526796124169 2645987106523383668 134850687080043422 11655024955520524737 14980355596067315456 7270871022495383353 9735111482012934942 1574619713110196359 8514105926615949224 5143762975712002125 6513863882230226957 12283976306285948177 1175576008362334523 16749482275301254175 7971869565754707723 1933891451930704359 2494585643948552461 9381995730008668776 16798605440159706701 3872283217761894925 4147456921510547160 3097976381390756950 12114343682615347799 6762958396429819400 17472900985064652354 4545533532878654700 15991293156771497862 13538341979073157658 7417313209837704019 1525093279654364004 5019337439560054030 6186859592669988861 5976748966167053777 15887016608287174759 4364182094586895244 465703914639640868 5668289857124096117 17893243315865014531 13313653838157552035 5610783030424782196 7818365857613533737 8822492592118982096 7820050099206616095 1591972739963839067 8501778114892310379 7392718895156854274 6883584505825730239 15539949519164130928 10692587064526324236 5899562474207542315 9022294065808725883 16336283702546255740 11360427644712357273 3568476081899273800 12732078207874489886 2641288698518593039 12
next_genome_id: 10100
next_species_id: 1
threshold: 6
innovations:
  next_node: 7
  next_innovation: 10
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9]]
  splits: []
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07021501136915864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4685015350344477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5669725099589626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18030047182183462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3755918811412755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5053697905649197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17048705087731975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2770407589556123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2538962408608154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9149979107324833, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4183145803767394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5894559118815532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34820713135396053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26398124529094535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35022570689644983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21672135548053006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.001828239059871617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19492817786827965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25124863421636157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9792569158579136, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4654089847170604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7987294196520045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8204742015432065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45112511014392376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9551140819563826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8214749786079634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8533732190861196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9050589774194093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7205175663028287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.018829734589527414, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8663466693206152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3003070953687137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06526025892121079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20179858470026102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.32797793266721786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3004852581815973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29910747118882064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3207146512698362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9705136988380172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4836095827292948, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10016570074288311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8596429868389575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01992299196223124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6211319098940322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5353060126631637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9478248947373586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1865303633435491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7464777261892939, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.647658661956162, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33896145631716235, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5307643977624776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4009282334350932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49476500195665185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5097149112442503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7348607099531435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47455236413159274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8648284289951269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06243336909718655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22207283621676943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1452575984321378, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30285891292943057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49902308849420884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5375862868569148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5869822939401785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08566436745150341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16576929632532056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19017368419572755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.058654933940235354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8992335840002204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9916818991044121, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09332801457718043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04396410900425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18988403264511944, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09994283232197954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10442960899769371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9278132410529485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2612959533274144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3665921943598611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8205329800406072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4814702616275317, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4678778834309323, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19865694432587566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.514017220652357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8392449305504204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9718157411347639, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3292454196845138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6251142031795103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04124286526925447, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6383829502174634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5177840620873717, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3815450656282715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.012816753243243717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8692782962058572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1157758665865134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13048273421616052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7639652370517775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5442320483967222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.039862743266394496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8447910721670966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.651015537669074, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7849201950161673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6162933391330254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35802337022231057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04588772566646471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46330352750540227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6558650355773543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6269968845965717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08756525375216428, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0544889795026835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9814379303251122, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.955476144817212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8026620827064879, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17814282889729127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09065374205547916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07429870279543227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.023553094592684065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7263117479150016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4469448990876086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9350200690154142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2084033021987428, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06100303877854807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5666216119332277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8958078615341902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20229944255090526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2740339186075471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.990119962890234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18641898553265301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5394703631058215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6297146240359583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8159679195149028, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6195818379980731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6582931598078594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5057335039709805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8352900603523079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6427671380157784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2362886280322385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30690415013888095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17186528065068707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7985649521508205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29016704573945606, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27912398472716893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.161618831419871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48810770667250325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8206721666276149, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6428823106298029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26910611694840303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23207981329194838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41938185842321185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5062473085547927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5096099674184014, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21964548558947472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37597306325373125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6096188584412681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4108326109817668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24006573389663277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05925270264444471, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06959131091261606, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2615213802058267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3979764451445684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05391034680733431, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9051002150256904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34729056096516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36449228550837676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5346472619194764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.373311795009607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8073285952049085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7665348846388049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33226421078060087, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49204264444117607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7355994300935627, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11331908769411125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.892162984874532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8162427849535545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04494189390175052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6355294377862486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38838365212451054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9768368765655986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2555942999774683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8139797321472353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4028850667852133, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.748894569088874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.26736795390889023, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5620226528723544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9180926855216713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9814236586039542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1150075418036467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6520546942695129, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21354429662114582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6227393064385094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9535351583448128, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23684558175069248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1396969081855759, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42483427782166383, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30894336503341013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8449254201601168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09913541592892594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6382817210123488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7718277273483631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802861678469834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2034278952242281, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40754648638651614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.47372235393882756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19735004652082155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5406864796929141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34687775607155724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.641402330338021, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7029913811014905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15487109223067508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5286941654670754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.687126986556992, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.021727337736781926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13048600054384862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9449383219266101, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4760424222849571, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5300459784622702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11650847208051096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3276650692785186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8341793752784767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5134161981900534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4085088807743813, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.872710150492565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6135319623691047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8561094960861955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7206560972994693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9273652361368812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34134813380432516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4588238787751635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.008215481537374503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39648907249539356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9031492813573745, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6420984252643318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03136994988359065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.882211111755741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5950021539562691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06881027142780538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8293708058637099, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.02545237549006596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18841936970223583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6518876022564783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8261529408889707, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4967075558791392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08856214387875516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10508351327834053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.42833321768527255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6112884072813216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8456326283039297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08029373411098994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7270444625782773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7884329159588874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8423057463747701, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32348000830350454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4424288584543228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42810441211746153, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44400019534554347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325298263153949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7219612941020366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29280165676110115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7398495784269634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30179545422007514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05908926375458101, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8044176037623398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5161869027188142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9519886922130756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7083155893618203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3113549232960888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7641952238117566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.894113287222948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7104997702415223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28780327174613984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04332255650497152, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13381536663927962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2706291902129909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.742147030426983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3094924465991953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08877667877170392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7475092157672252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.031012977672070452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9980543621035276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5645625147751354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3423796811134572, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9403986279085805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7493334001856005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20031575823649006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26212719019932784, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8583930238959865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4259502933207946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8660353923890005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05936333215953149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8927870916812783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.641193384276113, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5552922186272133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14551712906938685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.759341898234426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0959456250306665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5880653269286409, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.326476840144287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.146172145156936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29338036657209376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19535814730010825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5527753049391206, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7813373204674847, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8222849832644252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4516442077215497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.645724737286423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25547603463361135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26529810328332304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5888821273645279, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9664443379125041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6587794988770568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7512891918059259, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9788320052400712, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38984982224171394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114829328165572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10007081367797888, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4569328466560003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.562966466423727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7514513448272078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21329622891012412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7128540568415656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13717420872502606, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0334461473292873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06085899503938097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8719038697453765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.187306062394625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.430605332828057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22947719446209613, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5961824869344576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08947385153888288, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3650147739359899, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6871021889454025, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8103605027958094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5904010274673019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25453579323175557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4106496040289518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.989515153039003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20247442672980354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5323218268008529, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7208702134724088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8161042426192011, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26679551040820404, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6056469498739363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6308399075373476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6756176205142537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43556591356898555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1269016828029863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8932444363971801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8985911766444381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09968438311477557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5634868666707837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6247132586172557, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9445310378957341, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45932370905314346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5426642720536938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35114445190468757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.506904528566323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23260471623554757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8585922300706301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9251288437823093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7017145925999828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7392032699560713, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7266588010021819, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23682898208989056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5673560854853423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.861484887323807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8501061946468145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3089748137250752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6626711585187703, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1974513459836711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5766887067717659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.009680235427506512, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28051111055321676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44152972707199045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7960603618941327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21717179724983127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35703673531340496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03338400326377999, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11853949289796617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34474991094061735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9602366170826826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.865738585663941, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7217314391031826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8299982850333056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44286004253322675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4399941026807299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9541010189235035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3183555793068038, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6797053777196471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9651168302850053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6590297182174794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7840311096174748, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04200796880371804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5320742004130368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7980854804458197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9852840298279937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7963949238996515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30912208338032365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22146286388720848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8196116624559902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38056858243358116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.681981663744279, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.051510544582743734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07066125643268939, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791266555425306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3579026980217006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9593335458388441, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9288452023859062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7329854105655098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1782857670575806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05010520469487423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07942991198309501, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.691232996132827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04927076409701181, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274614358247892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13406638688062156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22649859694299912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.71699846648558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7760151543859226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13180361987067113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07157342723118343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12042423597790641, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15586461747999003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9203802109620505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9298358806766098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19440528509767985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07159927837780167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6934209856245213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46409945987261403, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30833000892702245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4468724902167338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6767141416720046, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04340463740188727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6945313865547205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3319559717669114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4144142292380808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8243559704177041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36849297481509913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08526987539827857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08546879548115771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42288328633082406, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3543474698397455, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7857749039700792, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49135135108978867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8350978567846417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8451451688481779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7700755039633449, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47037330588502746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10002101696984278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7023459397665075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7932183955390255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9497806854516391, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1422489054160907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8456981110874917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.014450021383328515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33653384115256557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39696456744244757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7179013826577649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.004141207741813258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5457876183342276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.01624386697339597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42193616102301745, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.726412005456563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5280023551980155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0865192612708745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5779027673601593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5317381244799573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05869407953360084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5318122673446801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8487771037446863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.634937655909364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32547086399695235, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0894359786591139, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9875792484174006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04100723826492958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3685054380501711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6493977790291081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.521420461274978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.824725354541497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11413984814364642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5542236143248231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7656233517410593, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08680106639324991, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5518531049996636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31625795415917923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6707202340900811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9397696755478986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5029435490863958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2666710630723168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.526674610481102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11232761717302342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7440308715716348, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4964928665951749, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43842179505427503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33547595590021784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5581022410497904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7193063812242857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15917126573281992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03652081196455881, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6632737227823566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9345706054648906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42396961652150567, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33747812838794244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4324937723936704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08010168609816426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33440417422014335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8353237028322893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5155438849358964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29539640214882357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12959533831807524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41228510059783385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36192469908210056, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.01489673161941485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.744106006898061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8923510441075677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6312150865255242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6417583504154045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3658285574093596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23589078197459923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9146602416754805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6550103975298562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10850370303815282, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5011695712639943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5657996498680977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7530536670526036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912542345487581, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6582483604112617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12207877548599733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9540923313116174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9729648590217586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6468501560993196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6520047468932191, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26983430261446695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4164902225839533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16955861577212916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4469293729253825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5080790437261584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44507335664498204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6580145597686144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27423195925362953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.866957333957175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9460734427693835, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7496971825508774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06864593853797474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5202816059763555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9747119854290505, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5244713228754729, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33655378430833327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2984850632166116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6158612384188471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5315228621162207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5890029244755262, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.411622283875535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24289121760151455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48312337122078386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9744599580819306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02627509447016174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43045308954494277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6511721863181179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7034155818281767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35452175802035857, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.297217425146427, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.015326507140448697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2869935124890177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44822479905650425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3941603112273806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3592777656594186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14981541900156126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.02710282636334327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9189889415971388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7045293392050425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2943564851231357, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19297203589667866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7361006074551564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4689885559327065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8269877271518786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08785084834089307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8774150872558175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2899791199964654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4354882233866799, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4687715325572632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4521540512014539, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05719132944169614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33553271091492554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7692377519696241, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8487604299112601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8834397346784464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31027578576514725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5499383024404043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08809244926424986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3755296693682275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.022212294439566627, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4096512516440123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8695475032059454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1564778873308892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4354759675177611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9252260417825142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4008329194977407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6547261031434519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7557571536510295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8971876022001242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7322928690761763, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09549572737435019, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.605644509220882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16998317837614607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8162861515423847, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.978560765684676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3936756202192353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6126988376054265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2651245302901133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6706115779480222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8713648724162593, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10319438997754671, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48724873030503546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8372396982089505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9595118072582693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3639719805735142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.788540152707645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3632670921867316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27355150608777734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4316092440000536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9913683148245482, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6615840098377599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6698495725329527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8208950124081575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.01887254025576679, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7607048346682859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07732308123845222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5771491578989691, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6618560873299375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1768539266515461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36634471923909984, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15017119815149216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2020075315175598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5668540907737958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8676343491413943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5864128660438117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40584613568387695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9344742299470239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22632919541714536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6818432715274525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04389379831005269, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5141638859589006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06177127625106116, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.420460517113467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2726519947718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9289457956363365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27347353477138836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8311363607100108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1368476986942313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7665397693349298, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4405793227384198, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3052185662978173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6560371944251862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21762676577379914, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8981293517573703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06779236497956442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1687570813859931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8072998308014971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4074621161696248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8409767643463875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0017035079642468975, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20593409469953627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.783168414429716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8487436785621916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.919242711089475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6591558266937718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10138159035228989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7415530594331841, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16418915363881648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6797784473593658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06202865016207926, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07105396520906004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06311723572784289, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6608048390312122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24249395135969953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8871108231786511, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6048176858585139, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33073449806077604, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1331965244255524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4849586735269886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5934110396730785, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12985066461539851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8107124808174859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9479983775040306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4189703087708496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.879341735791479, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4918959850514859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27210057312262736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7998295763691148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9504650948370943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9957585969709029, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1513909699824536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14537729319486803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1957820039913798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4201289624504556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8041969290600144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8484726165196583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7840244178903417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6415608456873201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49218499828329154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.886828828557779, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1356995775848242, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5015666542108821, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6916005463064188, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7981994482039692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07937454546931644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9344042863416353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.684936271841726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.02395397940452315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.805486998623143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0801474758556453, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24706276554334683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.514912830943113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3187396798354998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.39105352161296203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11422505340415312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4066504741236181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8713912835062039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.318864855958523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6445291316677328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11561244706979124, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9981529522460597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.049544341646192924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7715754559612704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8499082189094818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9169874275849075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31492099738222024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04994629551525698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.278266096204866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6740534837992451, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7440170047298207, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7220369673666154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33393368372702015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7667841043601369, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5839371131138413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20417792354728892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8057561301813818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3586804901440015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8378150798681876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35138112386321496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18093380519244362, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30725510980834425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8146269910145298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49596941491538526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49185433630095665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5051558348241929, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9650086031545857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43401721032761587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45642991196037697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38782939151447504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5341035144394364, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7230223525064983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7735847859758067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8935772151628947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8342555905791527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.050356403845585485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.812183508934645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05746159642558424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2457140863984424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8639992195485344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2826717673186747, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9621597770806412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8515833616996569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3575415294085922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6890181488908955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17943309441737987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7821133423287563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4153855046465966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.030326989931225734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5279542363662322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9703978766281258, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7215987723365105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6447884640727495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2486197617194943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5331610068494781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17850080067683693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9820288804790385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01663073574160845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6637215078797374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7829433736314859, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43836262137931925, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9228026688675284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5570652485286831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9927640033060587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011834039832685495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2768349178581253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4234146900605462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05373118922765441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47177997413352224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.428741237021673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9754962528443718, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37874305768501504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5911954223382883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3990260054636732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28363030315825255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4470979845656762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7922509954063288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49988658899238625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14678771749649688, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3285393519233015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29660467954327174, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45237225739655695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7523160958087356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7719205515746854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4621621300294332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44245676669359035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7941906715189451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1944754893927545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3032485472539188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.570287161357492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15821385861698123, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5891662175580334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06321665276821475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39995203387006595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02077228175684276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3684012870000162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5448251674134796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8554288938811079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7774014856304461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026180913549549656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.167257741388533, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8892875389052051, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8011612242456347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2705304126802892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41550558638982005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08938436812661488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8153094504915013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17088145597292326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7693548171485598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3385512414874938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47730979139080243, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13206753685696904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47690625071360104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8695870534232113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2571180517592939, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7268792065072469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7378655657369873, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6149449910063494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8614732065783841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3445769820472149, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09164141058651643, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26813944355619945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9496328783295336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6067592472241448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7661799389172195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.543803220773653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6931292800470854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.959590475270234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16688967954830014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.586550349983739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.374407181056599, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45716288498499247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7202623800472101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9876773346235459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29345118936464276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.664813435128703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1410360886387081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9051190764337536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6120870273821726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9664203437348675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2962446978504263, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10508856109528075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6082863134822791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6144890334453086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7358385029847923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3277959450651735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7488352004717698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7800027709194759, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851868455794462, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5659052585162525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8993918347094563, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.030051171721151126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6954494126781687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4994699597312904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5733130375926367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18919969741186748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37780349525124146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2507122761440044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9189790432059446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8634333867500801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5337677562793584, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7033945414737441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7365922086776215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.795794178889272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.930962485193964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23306794300649236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3038685144626969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05409333412596262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5151301133497999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9091512114389431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.116664666427583, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8279027387323386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5253030905499223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6157147690039895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2442239509547166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4472514521741098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4874449451783591, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7157893562674249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7908052101763485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04501884791319233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940555305679099, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.024982071179324716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1922154952601256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03834596048349481, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.669748768637477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1715821584007493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2595015853230238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02066678760546692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7778467897253869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6942882153219161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6240431317967208, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5503871260879785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33941884850225645, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.888763760153412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.938490025897813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7312188032971398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33596565854676275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7529986028923896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3802682585903041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7973717340532684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9771799742124665, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.830289372862856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.936662776393441, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.75536141512349, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08624269771941795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.514090734846621, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6817104023358171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18769736195065856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.637369708777995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7736499586925387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7964089887039063, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6138328587870525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3104281526934429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22016310234928893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8912292865157363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7447010279848092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4559986502197786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2156737132451323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10021643032408267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8069998850666786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2713021347909552, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14344381264700035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6100610363271106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3430758613038727, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9321147220487536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9869012301727509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3123135591497612, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23007350619658218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7357364297811695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06371573855706791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09503117089842861, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7247012526868792, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3247010656398954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5501712384466735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3873735017066702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7998596848785324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7325809001410146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9665701558266384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1939842093065125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23452097456285914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04116333244592085, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5031991597714089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.007476066896813016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12931477776259448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6937833020151416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3096694889267688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9342250018703175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7946113183750458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6423964159715205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30920498986228395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10862716988029608, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6658391517578213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26678512247345787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8949482004264595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8686578563744016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13277439647727207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7855160759297763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7331192007688241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4514045938119928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9474503954600295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7430677705539468, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.150383866958546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7227427179642034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37689909045622527, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15689702894637625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9919223396087129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5979344838290919, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8082486124885222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1710028309365843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5187180531263464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45849841915609413, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24298106969051503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906223098170444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2790323185197996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2825560340147979, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8597560145611476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204693198065196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5236187451987375, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20405009916983685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41039608839261454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1479038241382007, enabled: true}
species:
  - id: 0
    best_fitness: 0.009012068556838334
    last_improved: 74
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9989
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.08087655449057674, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5102901814440524, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6989716449753243, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.48252377584748585, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.310962573263315, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5036934541669456, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5568380077059487, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3757448100651164, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.17420595212060452, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.12810993548940885, enabled: true}
champion:
  fitness: 0.009012068556838334
  generation: 74
  genome:
    id: 7476
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47513905011826396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8345697244555483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39629161079549724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3159582678813946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7283846254989839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12821468187388252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8691439470402387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5752305036236014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2858308428819465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19649991498001018, enabled: true}
history:
  - [0, 4.7653047352990874e-15, 4.765304735299087e-17, 4.7414183456072775e-16, 0, 76, 1, 6, 10, 0]
  - [1, 2.3909944474399194e-52, 2.3909944474399193e-54, 2.379009437394403e-53, 0, 181, 1, 6, 10, 0]
  - [2, 0, 0, 0, 0, 200, 1, 6, 10, 0]
  - [3, 1.2700517475026267e-169, 1.2700517475026267e-171, 0, 0, 343, 1, 6, 10, 0]
  - [4, 1.0987316461900133e-202, 1.0987316461900133e-204, 0, 0, 493, 1, 6, 10, 0]
  - [5, 0, 0, 0, 0, 500, 1, 6, 10, 0]
  - [6, 1.3733973170787573e-144, 1.3733973170787572e-146, 1.3665130766493007e-145, 0, 695, 1, 6, 10, 0]
  - [7, 7.661152629140022e-23, 7.6611526291400215e-25, 7.622750619750674e-24, 0, 798, 1, 6, 10, 0]
  - [8, 1.8576756145520317e-154, 1.8576756145520318e-156, 1.8483638986985932e-155, 0, 823, 1, 6, 10, 0]
  - [9, 3.0808428346864515e-84, 3.0808428346864514e-86, 3.06539991621297e-85, 0, 958, 1, 6, 10, 0]
  - [10, 1.912788047211438e-106, 1.912788047211438e-108, 1.9032000768230853e-107, 0, 1099, 1, 6, 10, 0]
  - [11, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 1142, 1, 6, 10, 0]
  - [12, 9.389618742948202e-40, 9.389618742948202e-42, 9.342552688454315e-41, 0, 1268, 1, 6, 10, 0]
  - [13, 1.8134826311702205e-43, 1.8134826311702205e-45, 1.8043924354254307e-44, 0, 1342, 1, 6, 10, 0]
  - [14, 2.4990967948404377e-13, 2.4990967948404376e-15, 2.48656991497965e-14, 0, 1435, 1, 6, 10, 0]
  - [15, 3.4495121871107254e-25, 3.449512187110726e-27, 3.4322212903213553e-26, 0, 1525, 1, 6, 10, 0]
  - [16, 0, 0, 0, 0, 1600, 1, 6, 10, 0]
  - [17, 2.4994187291760446e-63, 2.499418729176045e-65, 2.4868902355991608e-64, 0, 1755, 1, 6, 10, 0]
  - [18, 1.7915864142221563e-85, 1.7915864142221562e-87, 1.7826059746419423e-86, 0, 1820, 1, 6, 10, 0]
  - [19, 5.356045331480534e-236, 5.3560453314805345e-238, 0, 0, 1924, 1, 6, 10, 0]
  - [20, 8.72849265031246e-182, 8.728492650312461e-184, 0, 0, 2035, 1, 6, 10, 0]
  - [21, 3.222567827059167e-305, 3.2225678270591672e-307, 0, 0, 2132, 1, 6, 10, 0]
  - [22, 1.9357015841653923e-80, 1.9357015841653923e-82, 1.9259987582319472e-81, 0, 2288, 1, 6, 10, 0]
  - [23, 0, 0, 0, 0, 2300, 1, 6, 10, 0]
  - [24, 1.2700517475026267e-169, 1.2700517475026267e-171, 0, 0, 2442, 1, 6, 10, 0]
  - [25, 8.585659813276763e-153, 8.585659813276764e-155, 8.542623653481537e-154, 0, 2553, 1, 6, 10, 0]
  - [26, 0, 0, 0, 0, 2600, 1, 6, 10, 0]
  - [27, 7.455076630847621e-165, 7.455076630847621e-167, 0, 0, 2754, 1, 6, 10, 0]
  - [28, 1.04237435028833e-76, 1.0423743502883299e-78, 1.0371493832990622e-77, 0, 2820, 1, 6, 10, 0]
  - [29, 3.9719655601385834e-288, 3.9719655601385833e-290, 0, 0, 2991, 1, 6, 10, 0]
  - [30, 8.426971418219748e-10, 8.426971418219748e-12, 8.384730693985203e-11, 0, 3064, 1, 6, 10, 0]
  - [31, 0, 0, 0, 0, 3100, 1, 6, 10, 0]
  - [32, 5.704835574683746e-63, 5.7048355746837464e-65, 5.6762397275692446e-64, 0, 3266, 1, 6, 10, 0]
  - [33, 6.854464963470164e-38, 6.8544649634701646e-40, 6.820106526740298e-39, 0, 3391, 1, 6, 10, 0]
  - [34, 2.4990967948404377e-13, 2.4990967948404376e-15, 2.48656991497965e-14, 0, 3435, 1, 6, 10, 0]
  - [35, 0, 0, 0, 0, 3500, 1, 6, 10, 0]
  - [36, 0, 0, 0, 0, 3600, 1, 6, 10, 0]
  - [37, 0, 0, 0, 0, 3700, 1, 6, 10, 0]
  - [38, 2.4727572089976976e-222, 2.4727572089976973e-224, 0, 0, 3832, 1, 6, 10, 0]
  - [39, 6.499347972056854e-19, 6.499347972056854e-21, 6.466769581580973e-20, 0, 3934, 1, 6, 10, 0]
  - [40, 1.0344672656383548e-152, 1.0344672656383548e-154, 1.029281933408201e-153, 0, 4044, 1, 6, 10, 0]
  - [41, 3.994615202536588e-86, 3.994615202536588e-88, 3.9745919425990236e-87, 0, 4129, 1, 6, 10, 0]
  - [42, 3.036634867361821e-27, 3.0366348673618213e-29, 3.0214135441049394e-28, 0, 4293, 1, 6, 10, 0]
  - [43, 2.73338804455717e-233, 2.73338804455717e-235, 0, 0, 4399, 1, 6, 10, 0]
  - [44, 4.095434637402029e-46, 4.095434637402029e-48, 4.074906013706338e-47, 0, 4404, 1, 6, 10, 0]
  - [45, 0, 0, 0, 0, 4500, 1, 6, 10, 0]
  - [46, 3.525607699953171e-71, 3.525607699953171e-73, 3.5079353696197707e-72, 0, 4626, 1, 6, 10, 0]
  - [47, 2.566078915434438e-32, 2.5660789154344376e-34, 2.5532162834814452e-33, 0, 4788, 1, 6, 10, 0]
  - [48, 2.0110654175615254e-250, 2.0110654175615255e-252, 0, 0, 4825, 1, 6, 10, 0]
  - [49, 0, 0, 0, 0, 4900, 1, 6, 10, 0]
  - [50, 3.9260214798881996e-17, 3.9260214798881994e-19, 3.9063420502995e-18, 0, 5069, 1, 6, 10, 0]
  - [51, 4.204668890625806e-85, 4.204668890625806e-87, 4.1835927233657074e-86, 0, 5180, 1, 6, 10, 0]
  - [52, 6.722303213283694e-39, 6.722303213283695e-41, 6.688607245638758e-40, 0, 5220, 1, 6, 10, 0]
  - [53, 6.375094896851272e-81, 6.375094896851272e-83, 6.343139332729539e-82, 0, 5399, 1, 6, 10, 0]
  - [54, 1.4999777142763357e-94, 1.4999777142763357e-96, 1.4924589816448569e-95, 0, 5498, 1, 6, 10, 0]
  - [55, 0, 0, 0, 0, 5500, 1, 6, 10, 0]
  - [56, 2.3504917801959764e-135, 2.3504917801959765e-137, 2.3387097923173645e-136, 0, 5621, 1, 6, 10, 0]
  - [57, 9.935490416963835e-160, 9.935490416963835e-162, 9.885655504183755e-161, 0, 5799, 1, 6, 10, 0]
  - [58, 2.3674235746429555e-75, 2.3674419014485985e-77, 2.3555565309590332e-76, 0, 5876, 1, 6, 10, 0]
  - [59, 4.305969445668355e-94, 4.305969445668355e-96, 4.284385503004976e-95, 0, 5929, 1, 6, 10, 0]
  - [60, 1.8522699839590787e-90, 1.8522699839590788e-92, 1.842985364168959e-91, 0, 6019, 1, 6, 10, 0]
  - [61, 0, 0, 0, 0, 6100, 1, 6, 10, 0]
  - [62, 1.8031778073548484e-58, 1.8031778073548485e-60, 1.7941392651875351e-59, 0, 6259, 1, 6, 10, 0]
  - [63, 1.5009887257269686e-26, 1.5009887257269687e-28, 1.4934649253370085e-27, 0, 6388, 1, 6, 10, 0]
  - [64, 5.054572192241756e-94, 5.054572192241756e-96, 5.029235831229023e-95, 0, 6414, 1, 6, 10, 0]
  - [65, 4.7951398493131285e-196, 4.795139849313129e-198, 0, 0, 6591, 1, 6, 10, 0]
  - [66, 7.106075935767393e-270, 7.106075935767392e-272, 0, 0, 6634, 1, 6, 10, 0]
  - [67, 3.189510964433026e-61, 3.189510964433026e-63, 3.1735233401246813e-62, 0, 6792, 1, 6, 10, 0]
  - [68, 0, 0, 0, 0, 6800, 1, 6, 10, 0]
  - [69, 0, 0, 0, 0, 6900, 1, 6, 10, 0]
  - [70, 1.8147916246269756e-104, 1.8147916246269756e-106, 1.8056948674701537e-105, 0, 7056, 1, 6, 10, 0]
  - [71, 5.4974810805269903e-42, 5.497481080526991e-44, 5.469924610855684e-43, 0, 7164, 1, 6, 10, 0]
  - [72, 0, 0, 0, 0, 7200, 1, 6, 10, 0]
  - [73, 0.0008850023093744982, 8.850023093745068e-06, 8.805661796379701e-05, 0, 7335, 1, 6, 10, 0]
  - [74, 0.009012068556838334, 9.012068556838334e-05, 0.0008966894996397725, 0, 7476, 1, 6, 10, 0]
  - [75, 0, 0, 0, 0, 7500, 1, 6, 10, 0]
  - [76, 8.284843317084802e-136, 8.284843317084803e-138, 8.243315018896115e-137, 0, 7691, 1, 6, 10, 0]
  - [77, 0, 0, 0, 0, 7700, 1, 6, 10, 0]
  - [78, 0, 0, 0, 0, 7800, 1, 6, 10, 0]
  - [79, 1.240131738568565e-149, 1.2401317385695005e-151, 1.2339155002329045e-150, 0, 7972, 1, 6, 10, 0]
  - [80, 1.852269983959078e-90, 1.852269983959078e-92, 1.8429853641689575e-91, 0, 8000, 1, 6, 10, 0]
  - [81, 2.4961257685018275e-05, 2.4961257685018274e-07, 2.4836137810974255e-06, 0, 8198, 1, 6, 10, 0]
  - [82, 3.005601568293559e-38, 3.0056015682935593e-40, 2.990535801400046e-39, 0, 8283, 1, 6, 10, 0]
  - [83, 6.9443932373947145e-15, 6.944393238494981e-17, 6.909584029524865e-16, 0, 8329, 1, 6, 10, 0]
  - [84, 9.690448257409986e-59, 9.722344915044548e-61, 9.64160592541982e-60, 0, 8441, 1, 6, 10, 0]
  - [85, 5.2056480334162313e-306, 5.205648033416231e-308, 0, 0, 8505, 1, 6, 10, 0]
  - [86, 3.00706219505815e-189, 3.0070621950581504e-191, 0, 0, 8606, 1, 6, 10, 0]
  - [87, 6.0259001253775575e-210, 6.025900125377558e-212, 0, 0, 8730, 1, 6, 10, 0]
  - [88, 5.873160429698905e-56, 5.8731604296989044e-58, 5.843720843662108e-57, 0, 8826, 1, 6, 10, 0]
  - [89, 1.4469494530167064e-61, 1.4469494530167063e-63, 1.4396965278799184e-62, 0, 8986, 1, 6, 10, 0]
  - [90, 4.730236924675996e-80, 4.7302369246759957e-82, 4.706526314590469e-81, 0, 9075, 1, 6, 10, 0]
  - [91, 0, 0, 0, 0, 9100, 1, 6, 10, 0]
  - [92, 6.661958752746595e-18, 6.661958752746595e-20, 6.628565265505356e-19, 0, 9232, 1, 6, 10, 0]
  - [93, 0, 0, 0, 0, 9300, 1, 6, 10, 0]
  - [94, 5.341872075579183e-200, 5.341872075579183e-202, 0, 0, 9415, 1, 6, 10, 0]
  - [95, 4.08733497285125e-33, 4.0873352807218605e-35, 4.066846946139313e-34, 0, 9566, 1, 6, 10, 0]
  - [96, 8.585659813276763e-153, 8.585659813276764e-155, 8.542623653481542e-154, 0, 9676, 1, 6, 10, 0]
  - [97, 4.039285631619507e-198, 4.0392856316195066e-200, 0, 0, 9781, 1, 6, 10, 0]
  - [98, 4.0878384059608195e-94, 4.08783840596082e-96, 4.067347858852976e-95, 0, 9815, 1, 6, 10, 0]
  - [99, 4.673847705200669e-10, 4.673847705200669e-12, 4.650419749624275e-11, 0, 9901, 1, 6, 10, 0]
# checksum fnv1a64 066fb67e5d3f8691
