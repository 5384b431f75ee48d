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

rng: 9388040454957874356 1127272642656090280 7872862203153630230 4582460250731178923 10375225918591708552 16729244265227137270 2396735914823846687 8044952163686450755 13849647655655857064 4221701223225891932 4009151941799319341 15000024722240614169 13833841218335284052 15513537866800271462 13687869877769072283 13110082936371082261 1069586514383829182 4790411978262966999 2411230450011731815 7549605190027290607 9639673032028489164 16953848873366237340 2278402260780156689 17934405348450522317 2684909806378131682 13287890811769048367 16137430735217302537 12644001170677136268 4522816231247433537 6912399871238210333 14512104191328407973 8490173983052356109 3891350088704156267 6690087887336732195 14402503469860107664 10419601423947352140 5428909176100842313 10361542688088082226 2952311249610473049 10213147866788109936 3018761630478767253 17951158957047818649 3126614226384788880 5839170394688112838 14376439566208031659 3472585090865235781 10903393748825310519 13914028415002954719 17665501626214326019 7395521560550209262 14363881888148464499 5176028852869841994 3663896731583124235 17745745359564082380 5097203812669771493 17016253417264296788 16219602098063572347 11327622599320583448 987962330660251628 4837535684324887670 7040667177312435088 18339610802225031220 3782616980752267851 5156170101916938562 3975008612404525843 9373374040555641384 17597035331644412499 9526075828174148218 3165827536966716871 16081409493237915663 18017717927888354963 14044222984442997332 880168871652198443 13001607664797751248 11766070866891288420 9446256588228164526 8446607296465053233 8333014207410315595 8102904160360536597 16007540793349790434 3405938968263490940 15777907030574746540 3429768489449929135 8597677732760001674 12531038174839894724 1536109008658669493 17609961592747712206 16630975045009722562 15120503197681181389 11850108652572516902 7351357739991894391 17396706806420985096 8460577758755061517 4837147144500820476 4439042054265239797 9952430565539605144 16765841789201204070 7583543555506250844 5276553630631216977 4741534243884454224 9530021728567089803 13182406010895971826 2513975472119191312 11733119550861709529 16022980116632951718 12590434456691780640 13374051699370191601 2107528878162840397 4766080341120640202 16561214756074164671 2485430592833227818 15659124408909516587 3607310497227702304 9860715755644169120 1037405011312678045 13259776539629204963 15346713338110424623 7956978036089435460 12901668484159295896 11410517162562766350 10306572788996107436 12493925929561014885 36155539216284835 11630502212748641410 14097539945135569764 424420398945739123 4636773356520973803 15189897493272052534 7016813346816993360 10806612111430676912 9481600486933707108 13086650387289440610 218953848088976429 1037907587798532071 15644304442922216888 5095875553040155185 67168737549987102 10184998755450185820 9450858191429475245 14846389056233678241 1092359629155866624 12963553686345110942 276086403618751357 1262021558560438969 15502254507827015820 17918037884620539749 1607564172384116277 14265429565919845767 3424931759330563174 12796870745315875045 7913946920937461093 18329841652178893423 6999539853438748536 15270201407141885817 2148077615912439420 15834954836977787232 8607082905007990233 6221820860507518896 4143117804916136804 658527541345899428 12207544375838728593 16583172269148493257 15972022869508052079 2267827706014497123 4813970328221873563 11427833253446887409 3979029673668054883 12428079122803200025 11482323228802373160 4679685077263838558 13965889825218452027 16887398917993537691 13112278693307037547 14028207336653496145 3756806047926579350 12769573957615274355 172217447725348141 2858451344935914024 11199478009944197795 7684889689726996929 16801122824287286832 9726205628935016961 2352004480605819053 4240333283706696859 730888097738456220 11493957269194688156 12668242763716257401 17827554129737555626 17136620318325651161 11473867823905322376 17299854325570033476 17787261423523803629 4918776615936268677 8830229986407989527 7040063598262635790 15242316503529525652 5650361899833553360 3016345433431255161 6475230822334113427 356999287953574854 16639645548166011199 8280499856827494316 3169626224477221014 2973701237586597027 8889398754446175385 8762660175099938488 6356791708856776769 2265808343403123450 15141396129214913544 13117403457870333184 1231309532807488338 5072963068589718460 10242757947245206838 9022283833738705309 8222919958919648468 13324550503565961242 8471839005178053702 14168189645151940906 2060607875913745175 14604061442391863800 1343789633337153553 7543307782658374043 12408244683853871417 2138687881499079779 15007680896466705138 5288635531551431130 7313290628519803135 13263058612814384569 2132324273989018983 704481484245698588 737153557943891304 1306520082863760146 14789701805624322802 13105819251253972759 14812904995054274782 7186464767317734425 8793357411761310195 15057887051340668522 7662603775806388771 13556785746089410081 13513289900517581836 15387289232143290455 11026588468719793138 172171772114912316 3666156272701037144 13365107596106044900 5097561505588315389 14245483689137569926 13473792472014597675 14418323346172730025 11859551812912571611 14468215246615566025 11990086739331601133 11915816226302642171 11700049484302289944 10757888244100182437 8586180041232657409 7737245409771983915 8126078326574738552 13826574841122599546 12188127567504571158 14230140874257907718 14204635704074188729 14034169657821513508 15045109393712693889 14796018264613958046 16889000096972386001 17128130607306846257 3742532088497454013 10505181772983061687 10148175931249071017 4324282426600462884 2173330208056945341 17848307709568483516 11252166540593848061 8249442880055515794 3816390764980466209 11271180683471704450 11193371538884229394 15087712198800829382 8637646352692976974 9703268087247549384 12870841218517619933 5917142659928534706 5873281730286321398 17780511491529555617 11899594817851725074 7970310784249049153 12988184188199447631 2750713410600994485 10376528527778390902 3131767914547215658 1633649219731968424 8149974277026020043 7074259014822653929 12450743514683795893 12205888201100273277 4007277602637991540 18301010533139085908 15829961955137913823 16682711703787655935 16583383595917349335 2340796741726203887 11417749107650251193 10411671792236751986 7730013816599714082 13477308483803816476 9320186577105721594 2379917392272681595 13375426664548334844 18332853064785849777 13916472307767541562 21
next_genome_id: 10100
next_species_id: 123
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 7, 23], [11, 7, 25]]
  splits: [[0, 7, 11], [1, 7, 10], [2, 6, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11372123008763636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5709446965616636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07155602195855296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.488742987653368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6343192322403786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6026001432124445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7170916988925196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5383031734132763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3342581861289815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.832868701366767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.581986831501716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06266343058313023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0977762721210835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7066238855725007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02038818149789065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34969575720875035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6458996625692137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6825198821769085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8211769149170167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5191276648066709, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.01468474743696456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.454953078067316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48613201214849266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.488742987653368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8045984942210764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23342611485123577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7170916988925196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5453362603124712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9792500821852013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.832868701366767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.581986831501716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.628358412529211, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.065153716049999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7066238855725007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02038818149789065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5026826379217765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.476604685462913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6825198821769085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8211769149170167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5191276648066709, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.013534263071599703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0376409381434506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14721997625496214, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.488742987653368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.145437195049705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6026001432124445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9165688017713847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2931090693652648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3342581861289815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5686135433653114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.581986831501716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06266343058313023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.065153716049999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4569043569262508, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02038818149789065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1626223070482815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.70561625802216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6825198821769085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8211769149170167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9640895437892072, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3883500077119979, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.505805602299014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4178527856981065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9806869790331154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5505537618389584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.006144788892091135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5302145520925257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5453362603124712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8136270320779797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28466708494647963, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3524684470176607, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23229120229021594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.986180617162841, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2999524297292684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22834896846945646, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5328086116657356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14921209500103005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6890908406823222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.895172869167525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.38652769698781286, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11372123008763636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5709446965616636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07155602195855296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9550895620357673, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9876509492791463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8157874368403721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5302145520925257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9785071345594015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3342581861289815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5464952676377087, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.581986831501716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.34003078198610137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2512155677229977, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7265005301754895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02038818149789065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7051050178042424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.5729288408495306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6825198821769085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8211769149170167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46583879114014004, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.013534263071599703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4037881104170407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14721997625496214, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5889943308083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6343192322403786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6026001432124445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9402543529163527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5453362603124712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3342581861289815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.832868701366767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.581986831501716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06266343058313023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.065153716049999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4594610443106766, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02038818149789065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1626223070482815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.612491216171201, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6825198821769085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8211769149170167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3839665318267712, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08754030970198738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5709446965616636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07155602195855296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.488742987653368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6343192322403786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6026001432124445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7170916988925196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5383031734132763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3342581861289815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.832868701366767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.581986831501716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06266343058313023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5432210327959581, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7066238855725007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5107803404864073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34969575720875035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6458996625692137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6825198821769085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8211769149170167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5191276648066709, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.01468474743696456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5709446965616636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5669707635049172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.733662610729363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6343192322403786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6026001432124445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7766673451588043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5453362603124712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5695842713722815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.573727394132317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.581986831501716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06266343058313023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.065153716049999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7066238855725007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02038818149789065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7476816886425002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6458996625692137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7743011342857327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8211769149170167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7049765152761822, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.01468474743696456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.505805602299014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4178527856981065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9806869790331154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5505537618389584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6026001432124445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7170916988925196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5453362603124712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3342581861289815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5944202778452383, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3524684470176607, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06266343058313023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.065153716049999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7066238855725007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.254783607324646, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.520577423433142, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14921209500103005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6825198821769085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8211769149170167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5191276648066709, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11372123008763636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9318646714913008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07155602195855296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.488742987653368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09799829510262881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9985046460315448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7170916988925196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5453362603124712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22777069201507572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.832868701366767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.581986831501716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3323173875945879, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.065153716049999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7066238855725007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02038818149789065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7476816886425002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.012516120368074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.779943004548715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8211769149170167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5191276648066709, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.013534263071599703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7854549803785167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14721997625496214, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.488742987653368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0694691800524274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9600480734503644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00784695251350212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5453362603124712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3907053171691006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.832868701366767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13373488785917037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49424563897720986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.065153716049999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.080162725759396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02038818149789065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.706278983896332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.70561625802216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6825198821769085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.911520308946159, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.127080674406228, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11372123008763636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5709446965616636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0590285911280457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.488742987653368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6343192322403786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23342611485123577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7766673451588043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9785071345594015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3342581861289815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2910071723364203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7009213499808631, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06266343058313023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.065153716049999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2367148791789093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02038818149789065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4976209583835871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6458996625692137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6825198821769085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1271969912368276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46583879114014004, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11372123008763636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5709446965616636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06701225340704195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.488742987653368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9876509492791463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8157874368403721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7170916988925196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6406007400328084, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7608500247205586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3131883356829883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.581986831501716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06266343058313023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.065153716049999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9710569345731903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02038818149789065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34969575720875035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6458996625692137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6825198821769085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8211769149170167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46583879114014004, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11372123008763636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5709446965616636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07155602195855296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.488742987653368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6343192322403786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6026001432124445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5263735108736154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5383031734132763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8400566740680202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.832868701366767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3305460398644748, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06266343058313023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.065153716049999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.307936330966599, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02038818149789065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34969575720875035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6458996625692137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6825198821769085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8211769149170167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.018133949447210473, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3883500077119979, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.505805602299014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07155602195855296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4705009680236985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6343192322403786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08215949791891904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5302145520925257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5453362603124712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1149579075469465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33864603509915625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3524684470176607, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3632912492974564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.065153716049999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7066238855725007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22834896846945646, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06454942287913001, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14921209500103005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6890908406823222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.895172869167525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5191276648066709, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11372123008763636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5709446965616636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14721997625496214, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.488742987653368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2977766272319426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4553352666564194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20261901437314234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5453362603124712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8897882340759753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.832868701366767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1468229672835288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06266343058313023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7153420131756394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7066238855725007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02038818149789065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34969575720875035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.70561625802216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.694084099924661, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8211769149170167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5191276648066709, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7876670390842686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3273803814762293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5247413156844258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3751930204859527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6034735616131206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5966955999126119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6591445628909538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10035889415535049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.88684362802564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0125235195344375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9112755871269167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6565413791334909, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.911687015827829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.40540364406066365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48302861892907345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5775306001286209, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9657666280148947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8209152399033108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5824398135655815, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1627414518830275, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7876670390842686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3273803814762293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9503638554293341, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3751930204859527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5287235367393532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5966955999126119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12772091379208872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10035889415535049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.88684362802564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0125235195344375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9112755871269167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26420065788877367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4346518407993347, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.40540364406066365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48302861892907345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.22545107483592, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9657666280148947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9138236579568493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5824398135655815, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1627414518830275, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6028774811639722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3273803814762293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5247413156844258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3751930204859527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2455575089503412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0164795844997006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12772091379208872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40389533938071887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.88684362802564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8104710427437959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9112755871269167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7480459232841608, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2739340481584605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.40540364406066365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5272818238568902, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5775306001286209, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49471630703657077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9138236579568493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5824398135655815, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.481869725196298, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7876670390842686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.070271580439337, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5816275022031049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1745967098883894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6034735616131206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27780474574439395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7265121605867517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03377873183752614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.88684362802564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12472403644222485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9112755871269167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.009751803785917834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.911687015827829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6839217364584742, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4134362994347688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5775306001286209, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9657666280148947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9138236579568493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5824398135655815, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0856480534713462, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.028311672182267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3273803814762293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5825976334612348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3125180609015508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6034735616131206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5966955999126119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7265121605867517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10035889415535049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2892663356037453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.591948502941956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9112755871269167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26420065788877367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9869300617979126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07986959275249783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48302861892907345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5775306001286209, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21475089115680346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9138236579568493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2892834789809873, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.597707290519307, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.011557353891843647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9847590210982036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24621253417902633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7830513349170762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6099922743429497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8899165328469578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7156621153400351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6214906721588804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2410133415607017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5893676381914742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7589079312602531, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04100299587382683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4061798476102996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.532747644113477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30886999642368684, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08171457266923533, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6178455126082678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9942124363100417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0842053442649484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.48685090077587667, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21065364145171853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9371735424765069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24621253417902633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18914229816823047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6099922743429497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39152581217955196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7156621153400351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6214906721588804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2410133415607017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.592967566147665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2392084924222375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6615881333835207, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.359266463142942, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.532747644113477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30886999642368684, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39963812944744515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6178455126082678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6813363460849793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0842053442649484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.48685090077587667, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.011557353891843647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9847590210982036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15716329481450403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8905392490002374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0327165025443081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6540892283805403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1085038966004612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2229338883464265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08084123387783071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5893676381914742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43317249620258663, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3871736334871086, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4061798476102996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.532747644113477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30886999642368684, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3951207464771174, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0713524646526111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.238721300038822, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.569209549537839, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08662620131637422, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7337791594323149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9847590210982036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15716329481450403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7147111641312345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6099922743429497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6540892283805403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7156621153400351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3135521330344768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.524396025036117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1903948817554761, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43317249620258663, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18228144356147846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7075364912558126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.532747644113477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30886999642368684, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08171457266923533, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0713524646526111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27763982393269604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6013951497324808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08628829700618779, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.011557353891843647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8803353466500805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4891361572821765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9290081219328699, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0327165025443081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8899165328469578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7156621153400351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11977350305265522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.524396025036117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5893676381914742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.049876966375689, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3871736334871086, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4061798476102996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.532747644113477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04163454049331611, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.01485960970176639, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0713524646526111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.238721300038822, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7523925933782516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8888128751707982, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.011557353891843647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9847590210982036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15716329481450403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7830513349170762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0327165025443081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6540892283805403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7920615457361356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3135521330344768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.669734889654265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5893676381914742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43317249620258663, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03777223796726337, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3974251339570558, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.532747644113477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2429151461624141, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.020089072774973918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0713524646526111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.238721300038822, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7523925933782516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08662620131637422, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27153821812906004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.547120730381581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4891361572821765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7830513349170762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.319327362260577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1404093682290737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7156621153400351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2139564703182093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1161285152186862, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.592967566147665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2392084924222375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2275501855275026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4061798476102996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.532747644113477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4060904831186042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.538247757430558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6178455126082678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27763982393269604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.43172575329324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41079912358977066, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7337791594323149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9847590210982036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24621253417902633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.016469831602018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7243846751563634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8899165328469578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7156621153400351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24448781991831375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2410133415607017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5893676381914742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7589079312602531, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5842238582351984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4406179137705188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.532747644113477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30886999642368684, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08171457266923533, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6178455126082678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27763982393269604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4870579621545537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8332093855764462, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11626714427996979, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7204140824835132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3744299871287698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9160941541826593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3970361614890976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15331663497193238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0032252529869536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23887904099182566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6516777327425513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9812859236805771, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243206039466763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8118081108311761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6605393702111504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21557582182795085, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5129831136682109, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4814463828835087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5674082223807071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3807396565795069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.44733599184259587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7118590588996496, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.045820511172393136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2837529098790372, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12115542501869164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5432826519088172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3970361614890976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15331663497193238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0032252529869536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6550605099959974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6516777327425513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8822767060393752, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.242072546453125, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8118081108311761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09883685349557825, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2677071999833992, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7542306546220345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4814463828835087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7928428746730236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12225349696317112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8100870325074603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0912694816956283, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.045820511172393136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1028607104334407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25551113733200226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0490043696997258, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3970361614890976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15331663497193238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.009423840477178, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23887904099182566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6516777327425513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8822767060393752, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243206039466763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29801532425337485, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.29963183028968043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2677071999833992, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5129831136682109, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4814463828835087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.600803453510448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10952712018428823, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4787365620333656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0912694816956283, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6437439571425079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38020817696145204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4649942059373156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.220166103612878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5505537618389584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17537031056972222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557359028768778, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4061530079723186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8842787191548387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6697676814096508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12090573192512177, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5739517748448812, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.559989585670211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2683054772993903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9530765601708071, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.676341726240248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33238392778320425, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1407494203790508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5377399793149724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7162172784517977, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6437439571425079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38020817696145204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4649942059373156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.220166103612878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5505537618389584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17537031056972222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557359028768778, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8278692540526291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8842787191548387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1603068177223523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05187708951791414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5739517748448812, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.559989585670211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23349325708189522, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1276040659812823, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6554164816885515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2862242791522831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4388240579640821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5377399793149724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.31835902791246107, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6437439571425079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4792033725539975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4649942059373156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.56090456423793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5505537618389584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17537031056972222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8336755577029709, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22559801541000624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8842787191548387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1603068177223523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6892985477172012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5739517748448812, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.559989585670211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23349325708189522, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9113750332757129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.676341726240248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33238392778320425, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1407494203790508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5377399793149724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01195050550960619, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4997937149279794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8113524658275603, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1452182587714559, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.015529645317006402, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3567124811873452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.688074360550481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.675662654226823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6452851415693589, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5887818520279262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06670606330267648, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.022854015334317523, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4651617263169792, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8930371684286325, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7569119453182691, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46861911225510533, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5082548290766493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07621728672176713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.555928709839616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4406530301298206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8177668939579219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8546090255854866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3158973159440419, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8540496175402101, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.584222347321112, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37342077242499444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7730177269263531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14308854432558016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02422343041939895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.765024845099148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.201173066576393, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6268616376591933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.264540436924102, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1649705691464388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2964753256614192, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5290608198667277, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1762743451526787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7193881766536547, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0965783424514262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15398241785268402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5683399631538713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0920964900770533, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32660150573042557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12113269248621483, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8198916921029182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4903191416140679, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6063362535306951, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.615332157740248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9196843772850156, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2630827208800284, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5555413399520548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7560295517066982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22553569258519857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06881018894847385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0477284104570113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3487712876100428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8775992525151777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9375769501474231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2475980580768109, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1253943537847704, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6575992633497735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3031399387810838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6509566878299342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.949317008809303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.720152396186046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1271622497295763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2988206587432223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40900022713202844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1448535249864669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2709557635877955, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2838318456586788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7920711861146866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01869689314618672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8996127233971942, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.007343282293736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3491356643258312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6176972959544509, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5139606784481352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9919877799486492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9659392426712325, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1104664885876634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08750965504611313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2627913984384884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0440686667487518, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.921620641438011, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.33594161177603227, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5327918359795905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4976262507739979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8191693360582436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3440478524492494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05070218749629152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2288735937640969, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6619839381028415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.086472360079765, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8821585923614923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7936151582065486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04354509932968731, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2641823304968729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19380696505157333, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8016185659505279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41750591873235654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6716404825457292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11445270198197915, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16098529407542717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7348644287510174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.119491516023575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5603231721256247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6954702110469105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4504562761036162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.061877797391312994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6444273540845202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7607407822722567, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6963023353216945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14013002601099045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4488368375940557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5739759226939074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13814706958489975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0083593472132542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06333720382321922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.350149576604518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0118665645744682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3106682963018301, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1116476836585536, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5093085303683755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.706023695774306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6321409182491949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6385293186951253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3265469750497618, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4997288078399413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6464924752230501, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4784798641627452, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7902651389167312, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6554233803978782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1427892209586703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5438022802185403, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8445150104108938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6220261758026462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2769162164951456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35573621995457705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9622571758725158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.046160998947494036, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28597806912531665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2188856787769207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4583474596342794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4080639915055868, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.578968237885479, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23717087585267269, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.584307681756219, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46141569803810956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4356380454775577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2908807584446844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5729008707082184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5926172091065076, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0817482670974585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8452622501510514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3281746042754788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9583011268585213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5579722847910265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6414536549061178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4766534678696641, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9465956954781094, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5175892230417654, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8476448623103134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.099873592758444, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.622272466416166, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1320549177914287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1211367329842004, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0714590536398125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.018024807584467062, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12253551597308882, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01568897205597381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6275190574241614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4377009323215151, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49599865771762586, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.072772525401192, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9563837129579562, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2090053526196286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5941187878657841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.518452967473863, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6561583012694432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5059330835823768, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.319357252892025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2327708271322992, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4945231656291745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8872569092012248, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2807190045560217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6558277809765216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25464498029885674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.874959280465239, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4869369087451876, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5829296428932671, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14540236443887333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.555274308664959, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5758768484452808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.985692938145596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.183687498206916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.02220836108562608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.120013402005591, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07695443383936051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1809560076326222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8556470523212061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0070390196215059375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6142219001835291, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4370059204884413, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11651619803759403, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3408523466775704, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9720547714502714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1755484860870457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6547929998741098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.40036082416305785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4136808681298941, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.372944819229018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9044372231445303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2793114699695436, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04709007219773777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3788053183976692, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22592459172874246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0633947339348313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45908289247724526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0264770715299583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45230656388404067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37469988731738635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3247799921663162, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7565394861688912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4336814096467476, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9788556744075252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.963276787426424, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09783717642758048, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7931099837114917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6805383098641236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0560209230148698, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5771219424936527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0118576179656775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03416169913645975, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3597644131590956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5534576795805941, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6727616814188144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.687787709597477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14045064524362783, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.262548821985524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36571522800417444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7104871912948817, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8941691988722917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3816194628828767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4167770828800239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.376586621785546, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0312805909739378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25096785033511654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.619331498458747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6009179512239573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4215086837626799, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2829896868316488, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9002786022307869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9274445417762321, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6386312475623478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0542601819580755, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9920073908396702, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8651205715211865, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4680698418979825, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5988520589708171, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8699134600495985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21308018477336155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08191629792462052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4567019163289332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23006870105910004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9317668548003218, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6951347024387468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.012778465219702606, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15838012499254359, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32769544281090185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7940316422061997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1347247883066296, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2814387056827663, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.961038925210639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23477579677017546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4661781612708924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15123560999208485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8101504112429908, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2480988289832267, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8985364480007183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2576508006500928, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2254851426662867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3274731156169612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6202515155976491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9883834541935839, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9417482174935148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9048704915641228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2089796361162737, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3661232330089499, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8011061531792039, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6426107888777313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1503098801929081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.001641030053576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21715616604198232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8910440067117024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4896218340883312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5694047938243503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6924829600127742, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23887904099182566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3363934367282904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41734198968173486, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4393179797996328, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.364575517890104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7755691880523423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.644054661914724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4257948941825712, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8115525796334944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.970409980841044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9494731234557303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.4756413618930875, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.894469774721257, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1503098801929081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.001641030053576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5949326117048961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1571564188305576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0413519383525087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.135227612041042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2035817273591087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20168477397562892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3363934367282904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41734198968173486, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4393179797996328, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.364575517890104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7755691880523423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.644054661914724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27347798492204606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8115525796334944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.026549640059725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9494731234557303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.9044547536174625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3125617059214854, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0167600940799744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.001641030053576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.256892975880217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7022948189915299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0239523146117917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7604351136959573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2035817273591087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23887904099182566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40640862397735406, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41734198968173486, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4393179797996328, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.364575517890104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7755691880523423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.644054661914724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9068444068062593, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0236615852997066, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0559594716476988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4288595755136075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.4185256679572245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3125617059214854, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1503098801929081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.001641030053576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.256892975880217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8910440067117024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0239523146117917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7604351136959573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2035817273591087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23887904099182566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3363934367282904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37202167465357694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5490263817712018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.364575517890104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5024076772660523, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.644054661914724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34944250846933933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8115525796334944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.970409980841044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6604164604451537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.684058702504461, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8103005950992284, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03775328553348056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8483980401174012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.971692333265499, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7556589708746662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9728873770994286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.733970756270426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28214574086815214, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3962501053802867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3342581861289815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1768550502403263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4356286147780754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.35765126356865007, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16039887393483787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3017463894874328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11559033255230383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03961429057408716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5779532538084243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3336208336803197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8017413412071832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4354843155738033, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03775328553348056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0676870963576026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7392486573787993, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7556589708746662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.330674517676445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.733970756270426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35045273277697087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5248915264447263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3342581861289815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.767009482166823, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4356286147780754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.35765126356865007, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16039887393483787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.289134391386046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11559033255230383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03961429057408716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5779532538084243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3336208336803197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.540296803524029, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4354843155738033, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1763883564221068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.505805602299014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4178527856981065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9806869790331154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.370394691205431, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.006144788892091135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1592548293351053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8634204883125594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9015342129616244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.321723801994182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3524684470176607, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06266343058313023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.178263316987861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2999524297292684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22834896846945646, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5786796968485626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7942262655415042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22307670784841482, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6589733414811874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05097990975953248, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3883500077119979, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.505805602299014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4178527856981065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9806869790331154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.363248494719948, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28894869935229245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1592548293351053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8634204883125594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9015342129616244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.321723801994182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3524684470176607, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06266343058313023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7138942842310312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2999524297292684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22834896846945646, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24051096292707885, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7942262655415042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1432006769083891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6589733414811874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.38652769698781286, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.539474805144899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.505805602299014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4178527856981065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.036322235052427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1576880764852153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.006144788892091135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9179993596296152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8634204883125594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.523440473506686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.321723801994182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3524684470176607, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06266343058313023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5419168678137434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2999524297292684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22834896846945646, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44843130028506223, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7942262655415042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1432006769083891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6589733414811874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.38652769698781286, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3360299313042482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.418485069242026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4178527856981065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9806869790331154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.363248494719948, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.006144788892091135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1592548293351053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8634204883125594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9015342129616244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.321723801994182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3708048283186482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7007031673045698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5419168678137434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.37605823002643524, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22834896846945646, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.676341726240248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7942262655415042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1432006769083891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.8336621515406666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.38652769698781286, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3883500077119979, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.505805602299014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4178527856981065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9806869790331154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.363248494719948, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.006144788892091135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1592548293351053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9463246022708213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9015342129616244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.321723801994182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3524684470176607, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06266343058313023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5419168678137434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2999524297292684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2606511545508727, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.142970278537281, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7942262655415042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1432006769083891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6589733414811874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.332783622289694, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3883500077119979, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.505805602299014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4178527856981065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9806869790331154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.363248494719948, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25171500722281737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1592548293351053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7625459423868599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9015342129616244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.321723801994182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3524684470176607, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06266343058313023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9074298374136565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8417090410971938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0700414637177327, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.676341726240248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7942262655415042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1432006769083891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.676214876502552, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.38652769698781286, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3883500077119979, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.505805602299014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4178527856981065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9806869790331154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.363248494719948, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.006144788892091135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1592548293351053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8634204883125594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9015342129616244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7981865775659025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5253035056592472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06266343058313023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5419168678137434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33666558149721565, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22834896846945646, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.676341726240248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7942262655415042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1432006769083891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.274922813244058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.38652769698781286, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.298352565846253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2239320875517858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6981109751708782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3817286076714048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32623930008795976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8076272656246138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.442422165927743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0655402203349351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3661288070249606, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8469571572637764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9268255871758301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37656840914574763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3817286076714048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8076272656246138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7542027564303264, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.38168971338831215, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4462307623450542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3661288070249606, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8469571572637764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25515687633298423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4857393340741991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6981109751708782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3817286076714048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8076272656246138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30491633152724007, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1397358261497343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14520297049677744, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.619894806343209, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8469571572637764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2785926851727796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0886706474772987, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3817286076714048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8076272656246138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7659159331807347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.289075844066608, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3311272648487589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07375987903206283, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06342871603988809, enabled: true}
species:
  - id: 87
    best_fitness: 14.060298083997234
    last_improved: 87
    created: 80
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015]
    representative:
      id: 9916
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.11372123008763636, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.5709446965616636, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.07155602195855296, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.488742987653368, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.012234554589083, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6026001432124445, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.7170916988925196, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.19332702976937366, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.084287917940342, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.832868701366767, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6559502045887642, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.05352323840537375, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.065153716049999, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7428999392928899, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.02038818149789065, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4813212820472788, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.6458996625692137, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6825198821769085, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8211769149170167, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.16793659894920732, enabled: true}
  - id: 88
    best_fitness: 16.85892307099744
    last_improved: 94
    created: 80
    members: [10016, 10017, 10018, 10019, 10020]
    representative:
      id: 9968
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1463051584584174, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8383616202233415, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5247413156844258, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8722165588545225, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6034735616131206, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5966955999126119, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.12772091379208872, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.10035889415535049, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.88684362802564, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5514345162939549, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9112755871269167, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.24389893656284062, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.4860147745333476, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6396215177478519, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.48302861892907345, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0155811002417112, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7680074065984276, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.4613489113189666, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.5824398135655815, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.766072363391323, enabled: true}
  - id: 92
    best_fitness: 16.85892307099744
    last_improved: 90
    created: 83
    members: [10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10088]
    representative:
      id: 9981
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.011557353891843647, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.964022982452637, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.24621253417902633, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7830513349170762, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.3240824897793884, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8899165328469578, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7156621153400351, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6214906721588804, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2410133415607017, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5893676381914742, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7589079312602531, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.373693085744829, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.4061798476102996, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.532747644113477, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.30886999642368684, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.08171457266923533, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4990118241628625, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9942124363100417, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5170673999281302, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.48685090077587667, enabled: true}
  - id: 102
    best_fitness: 9.623753288971955
    last_improved: 91
    created: 90
    members: [10029, 10030, 10031]
    representative:
      id: 9942
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.045820511172393136, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.2837529098790372, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.12115542501869164, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0490043696997258, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.3970361614890976, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.15331663497193238, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0032252529869536, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.23887904099182566, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6516777327425513, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8822767060393752, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9243206039466763, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8118081108311761, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6605393702111504, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.2677071999833992, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5129831136682109, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4814463828835087, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.600803453510448, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3807396565795069, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.44733599184259587, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0912694816956283, enabled: true}
  - id: 103
    best_fitness: 13.06612874240472
    last_improved: 98
    created: 91
    members: [10089, 10090, 10091, 10092, 10093, 10094, 10095]
    representative:
      id: 9951
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5704890414646557, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.505805602299014, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.07552592412959408, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.1980424022773244, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.21262836151704767, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.034614296291127444, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.3836471670579764, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7827787933841266, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.8220756128731779, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.8275154480381621, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.08416963753905232, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.11601095405265134, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.5419168678137434, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.18962938960020756, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.22834896846945646, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.0048849487243727285, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.57354030272061, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0309692743165675, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.0990172257721365, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.38652769698781286, enabled: true}
  - id: 113
    best_fitness: 7.470228332205167
    last_improved: 98
    created: 94
    members: [10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10096, 10097, 10098, 10099]
    representative:
      id: 9973
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9262573869425936, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.06624007493549774, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.674253054588607, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4302582786560358, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3992858184902398, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4084996505278371, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6500207361949477, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4448425065771011, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2647393574180408, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3360129515598411, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8778698725833043, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9735743497241648, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5239314960893497, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1946812441587877, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.0160561635589462, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.061882382234645095, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3957179442615426, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.46708213892592343, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5717673599307048, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.07116982791819726, enabled: true}
  - id: 117
    best_fitness: 2.124900472358669
    last_improved: 99
    created: 98
    members: [10083, 10084, 10085, 10086]
    representative:
      id: 9990
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.1510781138018022, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.8390178491278806, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.47846339450005615, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.11242658666573917, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0239523146117917, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.9191743800605554, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5533729792545379, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7100403371629731, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3363934367282904, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.39176760456250775, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.4393179797996328, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3841073325303248, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7412616365803663, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.644054661914724, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6690920128966742, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.8115525796334944, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3027557183564507, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.7405787856182697, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 4.4756413618930875, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.091715144689075, enabled: true}
  - id: 119
    best_fitness: 1.0779529567599804
    last_improved: 99
    created: 98
    members: [10087]
    representative:
      id: 9996
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6589125369914145, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.2609649290697567, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.20187956117503214, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7556589708746662, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.9728873770994286, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6026001432124445, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.6751635273819678, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2515148270385148, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3342581861289815, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.5078538248294917, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7515071990828921, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.06280155791267861, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.35893521121393257, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.289134391386046, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.11559033255230383, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.26382318042648656, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.15416206859434634, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.3336208336803197, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.5599311986551812, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4354843155738033, enabled: true}
  - id: 122
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10032, 10033, 10034]
    representative:
      id: 10032
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6437439571425079, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.38020817696145204, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.4649942059373156, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.220166103612878, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.5505537618389584, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.17537031056972222, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5557359028768778, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4061530079723186, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.8842787191548387, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6697676814096508, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.12090573192512177, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5739517748448812, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.559989585670211, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.2683054772993903, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9530765601708071, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.676341726240248, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.33238392778320425, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.1407494203790508, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.5377399793149724, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7162172784517977, enabled: true}
champion:
  fitness: 16.871466789696807
  generation: 10
  genome:
    id: 1081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.011557353891843647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9847590210982036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24621253417902633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7830513349170762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6099922743429497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8899165328469578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7156621153400351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6214906721588804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2410133415607017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5893676381914742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7589079312602531, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04100299587382683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4061798476102996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.532747644113477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30886999642368684, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08171457266923533, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6178455126082678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06163865226540299, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0319537033029507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.48685090077587667, enabled: true}
history:
  - [0, 0.5205183889036245, 0.005388490835391748, 0.05178902084669839, 0, 28, 4, 6, 20, 0]
  - [1, 0.5205183889036245, 0.010743903675595743, 0.07202197069389757, 0, 100, 3, 6, 20, 0]
  - [2, 1.4524992078702739, 0.032750457611146026, 0.17079615913066903, 0, 287, 7, 6, 20, 0]
  - [3, 2.538908610846371, 0.06170989328847436, 0.3076397364770934, 0, 341, 7, 6, 20, 0]
  - [4, 5.414422486224137, 0.1863987711368891, 0.6644999250028488, 0, 429, 6, 6, 20, 0]
  - [5, 10.202916495901073, 1.4913667512364268, 2.523393684992577, 0, 560, 2, 6, 20, 0]
  - [6, 11.02315900448555, 1.76124087540675, 2.838606817580129, 0, 620, 2, 6, 20, 0]
  - [7, 11.19892373139473, 1.281713579812315, 2.4592331887591983, 0, 783, 3, 6, 20, 0]
  - [8, 11.19892373139473, 1.4140877724819052, 2.6626723736666076, 0, 842, 3, 6, 20, 0]
  - [9, 11.19892373139473, 1.3863939271458288, 2.7386718256058353, 0, 900, 5, 6, 20, 0]
  - [10, 16.871466789696807, 1.429909484849272, 2.9383482073346143, 0, 1081, 7, 6, 20, 0]
  - [11, 16.871466789696807, 1.244241976935415, 2.737839305824682, 0, 1121, 5, 6, 20, 0]
  - [12, 16.871466789696807, 1.791022217741764, 3.1700754045915596, 0, 1220, 6, 6, 20.01, 0.01]
  - [13, 16.871466789696807, 1.6841658838349667, 3.191405553733985, 0, 1316, 7, 6, 20, 0]
  - [14, 16.871466789696807, 1.5221791728852545, 2.9257763651122826, 0, 1418, 6, 6, 20, 0]
  - [15, 16.871466789696807, 1.361905102897802, 2.904222402235413, 0, 1520, 8, 6, 20, 0]
  - [16, 16.85892307099744, 2.853749448142931, 4.735353940651689, 0, 1668, 7, 6, 20, 0]
  - [17, 16.85892307099744, 3.248123577710317, 4.6098916178732505, 0, 1700, 4, 6, 20, 0]
  - [18, 16.85892307099744, 2.406906392306367, 3.924820625222665, 0, 1800, 4, 6, 20, 0]
  - [19, 16.85892307099744, 1.8038512813379284, 3.274606444902458, 0, 1900, 4, 6, 20, 0]
  - [20, 16.85892307099744, 1.9717662922305983, 3.3050703041375313, 0, 2000, 4, 6, 20, 0]
  - [21, 16.85892307099744, 1.6638826366424622, 3.1666079940028546, 0, 2100, 4, 6, 20, 0]
  - [22, 16.85892307099744, 2.189954935741578, 3.637702399893173, 0, 2200, 4, 6, 20, 0]
  - [23, 16.85892307099744, 2.412749035510609, 3.8107570790008114, 0, 2300, 7, 6, 20, 0]
  - [24, 16.85892307099744, 2.720728448984945, 3.777273264015999, 0, 2400, 5, 6, 20.01, 0.01]
  - [25, 16.85892307099744, 2.395921253701087, 3.683526864843563, 0, 2500, 5, 6, 20, 0]
  - [26, 16.85892307099744, 2.2878532996036554, 3.8987681779055645, 0, 2600, 5, 6, 20, 0]
  - [27, 16.85892307099744, 2.404591722233607, 4.359034928282851, 0, 2700, 7, 6, 20, 0]
  - [28, 16.85892307099744, 2.493463146998898, 4.218974165144035, 0, 2800, 6, 6, 20, 0]
  - [29, 16.85892307099744, 1.7349680288567728, 3.5883513447963797, 0, 2900, 6, 6, 20, 0]
  - [30, 16.85892307099744, 1.6096212317598408, 3.2706242285224936, 0, 3000, 6, 6, 20, 0]
  - [31, 16.85892307099744, 1.9395881972113158, 3.5488916600481564, 0, 3100, 8, 6, 20, 0]
  - [32, 16.85892307099744, 2.210944146967928, 3.709005954736878, 0, 3200, 8, 6, 20, 0]
  - [33, 16.85892307099744, 1.5250797763885036, 3.3164695964545188, 0, 3300, 9, 6, 20, 0]
  - [34, 16.85892307099744, 1.9013617620412644, 3.4943154432197345, 0, 3400, 6, 6, 20, 0]
  - [35, 16.85892307099744, 2.335100771875274, 3.8713142684022817, 0, 3500, 7, 6, 20, 0]
  - [36, 16.85892307099744, 2.405384383558704, 3.9604587718251674, 0, 3600, 9, 6, 20, 0]
  - [37, 16.85892307099744, 2.267465288630048, 4.305994047697565, 0, 3700, 8, 6, 20, 0]
  - [38, 16.85892307099744, 2.508010081682676, 4.055435264785905, 0, 3800, 7, 6, 20, 0]
  - [39, 16.85892307099744, 1.8986687050360727, 3.725819752756513, 0, 3900, 6, 6, 20, 0]
  - [40, 16.85892307099744, 1.815039676735272, 3.446341134736595, 0, 4000, 5, 6, 20, 0]
  - [41, 16.85892307099744, 2.4413478915371614, 3.989218363916925, 0, 4100, 5, 6, 20, 0]
  - [42, 16.85892307099744, 2.500773238822481, 3.9811343588908397, 0, 4200, 6, 6, 20, 0]
  - [43, 16.85892307099744, 2.4309307947580514, 4.019352386157809, 0, 4300, 7, 6, 20, 0]
  - [44, 16.85892307099744, 2.377936687207345, 4.119719527695554, 0, 4400, 6, 6, 20, 0]
  - [45, 16.85892307099744, 2.78669530340248, 4.068644309168245, 0, 4500, 6, 6, 20, 0]
  - [46, 16.85892307099744, 2.435362813208505, 4.295731997724121, 0, 4600, 7, 6, 20, 0]
  - [47, 16.85892307099744, 1.8527863626700445, 3.5352590287900116, 0, 4700, 7, 6, 20, 0]
  - [48, 16.85892307099744, 2.10892218020234, 3.7447126232775103, 0, 4800, 4, 6, 20, 0]
  - [49, 16.85892307099744, 2.0705548885199345, 3.6165663643772983, 0, 4900, 5, 6, 20, 0]
  - [50, 16.85892307099744, 2.205855293346379, 3.777401746093563, 0, 5000, 7, 6, 20, 0]
  - [51, 16.85892307099744, 1.745642162503323, 3.640836433340351, 0, 5100, 7, 6, 20, 0]
  - [52, 16.85892307099744, 2.333658022973023, 3.9708557235976234, 0, 5200, 7, 6, 20, 0]
  - [53, 16.85892307099744, 2.9298840634515178, 4.187044206537353, 0, 5300, 7, 6, 20, 0]
  - [54, 16.85892307099744, 2.224399712320494, 3.694912403912682, 0, 5400, 6, 6, 20, 0]
  - [55, 16.85892307099744, 1.9746983508413722, 3.749970262387276, 0, 5500, 7, 6, 20, 0]
  - [56, 16.85892307099744, 2.2924027564545586, 3.880481554198637, 0, 5600, 6, 6, 20, 0]
  - [57, 16.85892307099744, 2.1653888333117823, 3.8478200043347357, 0, 5700, 7, 6, 20, 0]
  - [58, 16.85892307099744, 2.2986299800108854, 4.089032586335914, 0, 5800, 8, 6, 20, 0]
  - [59, 16.85892307099744, 2.1740795787756353, 3.835925541340807, 0, 5900, 8, 6, 20, 0]
  - [60, 16.85892307099744, 2.0215411979888844, 3.865970432491502, 0, 6000, 6, 6, 20, 0]
  - [61, 16.85892307099744, 2.0477483851009346, 3.858835340187554, 0, 6100, 7, 6, 20, 0]
  - [62, 16.85892307099744, 2.074165383495363, 3.315066079972903, 0, 6200, 6, 6, 20, 0]
  - [63, 16.85892307099744, 2.419479016086686, 3.776997273671962, 0, 6300, 4, 6, 20, 0]
  - [64, 16.85892307099744, 2.1909534780033493, 3.7315591524022276, 0, 6400, 5, 6, 20, 0]
  - [65, 16.85892307099744, 2.222241538065074, 3.7818589617893448, 0, 6500, 5, 6, 20, 0]
  - [66, 16.85892307099744, 2.126337528917524, 3.42356741741722, 0, 6600, 6, 6, 20, 0]
  - [67, 16.85892307099744, 1.819915077930282, 3.513795774899638, 0, 6700, 7, 6, 20, 0]
  - [68, 16.85892307099744, 1.701445878967265, 3.3494977377299207, 0, 6800, 6, 6, 20, 0]
  - [69, 16.85892307099744, 2.142290775010548, 3.6114567653424365, 0, 6900, 6, 6, 20, 0]
  - [70, 16.85892307099744, 2.071487093912201, 3.3943714793234867, 0, 7000, 9, 6, 20, 0]
  - [71, 16.85892307099744, 1.649390473639319, 3.523501358034995, 0, 7100, 8, 6, 20, 0]
  - [72, 16.85892307099744, 2.3835308932208665, 3.6653777350768584, 0, 7200, 6, 6, 20, 0]
  - [73, 16.85892307099744, 1.695038119059983, 3.2192610247941658, 0, 7300, 4, 6, 20, 0]
  - [74, 16.85892307099744, 1.886740527608242, 3.830386097122017, 0, 7400, 1, 6, 20, 0]
  - [75, 16.85892307099744, 1.517190916502095, 3.3609275149649087, 0, 7500, 1, 6, 20, 0]
  - [76, 16.85892307099744, 2.0016093761903218, 3.491654595088806, 0, 7600, 1, 6, 20, 0]
  - [77, 16.85892307099744, 2.2011788896575393, 4.037685374858015, 0, 7700, 1, 6, 20, 0]
  - [78, 16.85892307099744, 1.6638133934085217, 3.632919785944665, 0, 7800, 2, 6, 20, 0]
  - [79, 16.85892307099744, 1.5241311196164926, 3.500176490365489, 0, 7900, 2, 6, 20.01, 0.01]
  - [80, 16.85892307099744, 1.55844069038914, 3.393533311042998, 0, 8000, 3, 6, 20, 0]
  - [81, 16.85892307099744, 1.4072356164300992, 2.9771961117030292, 0, 8100, 4, 6, 20, 0]
  - [82, 16.85892307099744, 1.6405207479758812, 3.324755478110275, 0, 8200, 6, 6, 20, 0]
  - [83, 16.85892307099744, 1.4551984137966147, 3.2042748712976814, 0, 8300, 6, 6, 20, 0]
  - [84, 16.85892307099744, 1.721415406123127, 3.3387263332888995, 0, 8400, 6, 6, 20, 0]
  - [85, 16.85892307099744, 1.7964767369205725, 3.691981043766699, 0, 8500, 5, 6, 20, 0]
  - [86, 16.85892307099744, 1.3597301393671575, 2.852381165475807, 0, 8600, 5, 6, 20, 0]
  - [87, 16.85892307099744, 1.6922565334586295, 3.298548876013553, 0, 8700, 7, 6, 20, 0]
  - [88, 16.85892307099744, 2.132711021614276, 3.706735217421229, 0, 8800, 5, 6, 20, 0]
  - [89, 16.85892307099744, 1.3843270316860978, 2.8923124265372975, 0, 8900, 7, 6, 20, 0]
  - [90, 16.85892307099744, 1.2803885482128237, 2.936851964628493, 0, 9000, 7, 6, 20, 0]
  - [91, 16.85892307099744, 1.5894269205932197, 3.2402627357960676, 0, 9159, 10, 6, 20, 0]
  - [92, 16.85892307099744, 1.5254530270341824, 3.112087700613719, 0, 9249, 10, 6, 20, 0]
  - [93, 16.85892307099744, 1.5049842930165291, 3.098990404246344, 0, 9328, 8, 6, 20, 0]
  - [94, 16.85892307099744, 2.484375684145979, 3.932138837008656, 0, 9446, 8, 6, 20, 0]
  - [95, 16.85892307099744, 1.7567762841834849, 3.497121218315641, 0, 9519, 7, 6, 20, 0]
  - [96, 16.85892307099744, 1.6351486921950686, 3.141116826379847, 0, 9631, 9, 6, 20, 0]
  - [97, 16.85892307099744, 1.408589739124024, 3.2576661643897125, 0, 9707, 9, 6, 20, 0]
  - [98, 16.85892307099744, 1.7098237532792597, 3.3451053080292636, 0, 9814, 12, 6, 20, 0]
  - [99, 16.85892307099744, 1.5087491970769165, 3.3131686738112744, 0, 9980, 10, 6, 20, 0]
# checksum fcdde02f5e9a05e1
