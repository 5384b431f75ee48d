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

rng: 4407077816999217321 13856859223652563164 6864626541685935387 13887320954261359712 12551999185049418210 1020201758584723702 3615470470633362656 3876952112827612839 16041965553153560071 14010145181392010081 9375838945898471777 12427038439082020156 10149221532346090511 18365013083726225515 12745780224213573797 18218294381780282721 17718055605098763150 10815562034691337610 18081584314444223627 14888479423748282170 6353136278366192603 8194291197212086305 1879300676948084382 11470142582052557825 4291807611922083110 14371596440365095037 1831020434840412012 5644710712791146742 4676990027362103482 9067006159660512474 10656593481865860944 12961217351620730750 6687601353216494838 9848563558202853811 758641607718423213 9374721648366321822 13296733583770955678 3597856055735214010 11416738121623970255 7250492078619106826 8754255044299001858 1229230753746955157 6931553721510691069 3641414116636773861 14597827361519471711 1915860643342506290 10572932451047361913 17213262570767796808 5822391707851581382 15291239890289715774 84919718766573088 13226397773439443918 10928689295096749507 12544649246483091609 10856711176475554503 2093078794675470877 18192766320578288514 10228314069548097632 5508171140051537239 10852333533743069834 3013712100565106995 6909163426753276855 5359775311724752794 6217998195865040932 12578386985141288428 10091064629554369502 15386795518231415640 12297366613757994360 167079267831368537 5513460288533372895 1003498681529389489 10616548118618027571 2398086524773243234 8374498863875861030 12239926429711748043 15767666855785547525 18393560848527327569 9151759591650580383 10141617341286921106 4951154160898595447 9904860060481017555 3918884077572638633 11947998105919459538 13284604078906161203 11980946936648314485 1767708407397458288 15343623182582747587 7979638086118604969 961034415451806337 14433501929799366656 12380236117515910919 1914423098404801271 5680616071589589319 6020197169308956661 16069692101292583567 2053021093905067791 13749824120963636286 18216792932291063354 4306613814446893573 1504874170424551882 13067463179224362869 9305644776293395527 17874946757457816238 5958304319930646993 1249450322985179216 1591748700699298556 16141094147721999051 14123038777799212486 15485841700896117795 4823077140323824647 15666201915516839458 14679331638688584156 10424698385507864944 4084918059958423657 10929763388989418907 2652895433344174126 2152154316956653725 15304673883103504553 12892814259430544471 5247851659049093468 10990018238213776644 12469723121355033252 4205710898050905581 12901333261178615527 14209429768597598534 1094779798194333228 17385664607232517849 10649524694188480934 14589154351566680994 5217438368423188515 5497233266568617853 13121813315200324288 1263016661621539244 8274934954295201475 11945882998588452977 7222245557510277256 4267378453583373434 6354680896511637116 2966917588320981279 7361829484000731750 3157076303113027711 7473187790268632827 18298877275821650307 4605432689006184097 13174317719795829614 17208112190188005766 4932538023201761169 10461423828738720885 17932833900526655814 12151328729384402373 13531210121392847518 3325135649889877139 8935516057916872476 13008505511424295545 15621806273548328454 14782491979789964995 9706702075347685267 8693330892444882058 654978379256354490 839982868056083308 10073896950258988700 1081093605668054771 5614637572721822024 6536765697752846848 4947910238944158453 14473265422495308406 15123724120303552516 18079603929311854921 16694053188506195235 5906667623075724986 11831068043006371201 15294127028079549893 15563208121932185761 9230132932747473537 4008201449143784662 3521173189535081280 5546373725406895124 16458248131653557551 13739695063662445719 17248556106456534883 12836819794001460668 10828456198282415346 3977931722696955594 5795583315396429551 6597635633199847652 14016675108497654794 12997922415459553926 11773185550839836298 551611204056690734 2517502580381418065 418753752230974825 1939500975686577676 12574975559767850634 14320065973125668235 6422036207145286392 15361416512527407911 8673783354694381030 695102366129570055 6133140619931220469 117694292586021494 14614334007911661141 11508093333738402357 15794167714468433236 3211761873725895765 689427254515863592 15353479082894383331 104358693353119750 14750123501077223541 18138802625283807634 6032848116181304704 10465240438212769556 11460567658242745806 13889192112285395641 846474393193361270 16348080896911266871 12694245007321891489 16955523699291540365 12499981672731240361 4251102436220166768 4440785499627678568 12870235490580127112 4379651274338609132 15629520156561405712 14852488816707358346 8774976518603299265 12357603031552130219 14812495892495498583 588391480661665136 3339265296848685308 8781496330432744351 1999736423549208511 3146094781620550171 1737460632439330172 7841949401409927373 5612530608759822643 16451156815266331203 6801686275436716567 6076995206171112284 3077245475154420002 15371207202242589708 10934338043928730518 13683704401477548408 16538876906051183437 6357291692945510264 7405898609244143434 11639313597014855858 3398538679265385315 2908310738566055064 9838046850650642473 17145377932326548267 8304961328284964793 14239448288841697343 13270048961050328253 2572696314153670335 14539858476579371282 17950695071882109938 8629187055612091000 13105197270944836409 3749088462313401504 15606892607582564764 16060716398848718116 10763474162659027412 15758222928623472773 15181043020648451942 14232599668885438476 7956083963822768776 2014475773752434147 10645151057673099402 9386786007180088060 17302827413717045117 7369015344009016388 15817429351740666697 15166008121212533054 15865494309692902954 5817350874526138715 17095103196872150758 16496388914038185847 18193687230005762479 11638205276618523567 12074014639053296240 1219369126134996289 7724757153825986279 17883038358054256109 12925790426173741833 4669228519944028542 10936525343244066935 8903850760154175915 7479160138975812645 14083820869623428570 4920425903634166731 11333370876392243018 17564639088455684410 12882563662055628691 14041560767002231208 3065151207464981032 7965668192392834995 3799611156645345653 280228903275792866 9865305073815003667 13426143200828628745 1425950875970943433 12997801062097689096 16871881928622802983 14995268267206439884 5870416164453149146 9662930264908846215 8731011397018613197 12879631745159141161 1129394873292951260 16513387207034615633 5132852081119726640 264949855943134078 261
next_genome_id: 10100
next_species_id: 116
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 11, 24], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 8, 23], [11, 6, 25]]
  splits: [[0, 6, 9], [0, 8, 10], [2, 6, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950299754701394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.597305174189058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.640752562160507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.249310492395863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9122374822542123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.794918145734971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4032466182910803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6446564031738595, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3777367020680549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8475395592024193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5820408816867242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.242564482305642, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950299754701394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5803155140994978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.640752562160507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.249310492395863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9122374822542123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.100341742809889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7744885335560956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8184098003828104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0964919346313837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3777367020680549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2093048617750135, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.7547926931537927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3765379917208083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4383114810508677, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6945370957995705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5803155140994978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7797965214726525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4354556001729258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.423460767831376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6286268397835364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.100341742809889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1481735801163775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8707558764194787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6125939130637991, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34673053861354375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9531769637152145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.6685761853782655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9377646813484108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3765379917208083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4383114810508677, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950299754701394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.597305174189058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3770058501268445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.249310492395863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7329177902569972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.794918145734971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4032466182910803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6446564031738595, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.666256651126717, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3777367020680549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8475395592024193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5820408816867242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.242564482305642, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1230997337941093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0760630945407192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0261823198818836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6300666970394052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4212171041162511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44700488975887676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9122374822542123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1870725738128178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4032466182910803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1418135225734316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14861712602641464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07419749924145458, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26117056118831083, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1944435776417142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24167549248594722, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950299754701394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.597305174189058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.640752562160507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4212171041162511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9122374822542123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.794918145734971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4032466182910803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1418135225734316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6194731385924138, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12370291059463959, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6440165354072551, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8475395592024193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2259699270059858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.242564482305642, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36060225858860084, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5803155140994978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7797965214726525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4354556001729258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.423460767831376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9122374822542123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.794918145734971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1481735801163775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6446564031738595, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9697182027016218, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3777367020680549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1589087507643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5820408816867242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3342003955600894, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950299754701394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.140134530710538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.597305174189058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7780908315068562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1245316887944568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9122374822542123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.794918145734971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4032466182910803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.724071886268482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40631428565912775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4383102545301876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5820408816867242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.242564482305642, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06231187521521828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5803155140994978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7797965214726525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4354556001729258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08567861232845547, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6286268397835364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.100341742809889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1481735801163775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9101434643361728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3453448562952993, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3079915238553127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9531769637152145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8564468717244821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3765379917208083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4383114810508677, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950299754701394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9085995262386792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5803155140994978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1409738320383478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.32139087182620285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19534246143593384, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.423460767831376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08727717445554406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.794918145734971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4032466182910803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9101434643361728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09134242964041628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3079915238553127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4966262548527622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.636036468594166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7723029629588885, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5135629740563802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.242564482305642, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.01931143985265857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5803155140994978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1380507421684645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.249310492395863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6286268397835364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.100341742809889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1481735801163775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9101434643361728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3079915238553127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4668802583026777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7723029629588885, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.40918602968728457, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4383114810508677, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.161726780532239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10616417328331806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.640752562160507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.627921705399873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4212171041162511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36493698075984066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6286268397835364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.794918145734971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.565224993868275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1418135225734316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19578987914807194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3079915238553127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9531769637152145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5820408816867242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6937081667671747, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.029590795203360783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9721736740926223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42925275782656747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7797965214726525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2829890234886605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4354556001729258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.423460767831376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1927976307573307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.100341742809889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4032466182910803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6355442432418712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2443910543850367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3079915238553127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.618043584058586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.038528143868543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.240049728682631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0261530619645773, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9072506160477447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.597305174189058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8213734586663368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6937732501677469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4212171041162511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9122374822542123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.794918145734971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4032466182910803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1418135225734316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3079915238553127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8475395592024193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6253723048243491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2456579652232196, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.242564482305642, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950299754701394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7007993581487995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8755204987039628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.640752562160507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.249310492395863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.021352657159410537, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9815704442129554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.794918145734971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.138460769129224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6446564031738595, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3777367020680549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07209430154021246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8475395592024193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8365715353026051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5820408816867242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.242564482305642, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950299754701394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7962342427223013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.597305174189058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.640752562160507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8890294054632284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9122374822542123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.794918145734971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4032466182910803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1418135225734316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3079915238553127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42260911725866, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5338229220938006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5820408816867242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.242564482305642, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.035475874423274156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05503231225150177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685941250280339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9963164382926916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3248732145679165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5623215457903321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.299992905306589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.357188599552235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.153275069353347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0090083768771279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8982787473512459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9255490951728831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9704663564746083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6193303336602413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2851290009857952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1646378457138495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2988678490107131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7125205495681844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1806987563835274, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39626139473639466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05503231225150177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685941250280339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3963930653448937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3248732145679165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5623215457903321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.299992905306589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2030419172663627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.153275069353347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0090083768771279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8982787473512459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7073624846027862, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9704663564746083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.31245666882586076, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2851290009857952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1646378457138495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2988678490107131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2216283147647071, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3508983133535406, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.013199665304777737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5638769066580221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685941250280339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8120932976792132, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.563593923174626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4851737751877059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3238906356417735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.357188599552235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5887637171259559, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0090083768771279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48694315644062713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0492555095408074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.119953192515042, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6193303336602413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.525727877855276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1646378457138495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6090522110880899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2543277482954818, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1806987563835274, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.035475874423274156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5793759106780991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685941250280339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9963164382926916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.023190982757325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4851737751877059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.299992905306589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.357188599552235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.525653606864896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0090083768771279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6955600825963593, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9255490951728831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9704663564746083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6193303336602413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2851290009857952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1646378457138495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6090522110880899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2543277482954818, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1347858958375954, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.035475874423274156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5793759106780991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685941250280339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8120932976792132, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.563593923174626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4851737751877059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4555752928455874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1456765944763783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.357188599552235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.972169165547796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9841738330837724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48694315644062713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0492555095408074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9704663564746083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6193303336602413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.525727877855276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.184110835658137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6502163321210243, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3277112950725365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1806987563835274, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.01465142801624978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05503231225150177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685941250280339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.040527001902570525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3248732145679165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8018583212473103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.299992905306589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.357188599552235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.204192173663782, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0090083768771279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8982787473512459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.26702694941839056, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9704663564746083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.043943653006985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6612615558321429, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1646378457138495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2988678490107131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7125205495681844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0900933557144135, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12235186254721002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5793759106780991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685941250280339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8120932976792132, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3248732145679165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5623215457903321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.0308361402196944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.357188599552235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.034622613254595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8914894029573112, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48694315644062713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.016679325738563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6356219526381452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6193303336602413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.525727877855276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1646378457138495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6090522110880899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7125205495681844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1806987563835274, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8055460411505653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05503231225150177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685941250280339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6894340500592933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.563593923174626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.475949060828276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.1489488226480935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.357188599552235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.153275069353347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0090083768771279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48694315644062713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0492555095408074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.982605080336714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2230977845593787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2851290009857952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.705568515934071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8740988261271214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7125205495681844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1806987563835274, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.035475874423274156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5793759106780991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.662082976389284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4535778280772251, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8835691173095603, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4851737751877059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4555752928455874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.357188599552235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.114403144001601, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9005729259957207, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7947811150984418, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4467418610637703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9704663564746083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.504862578968819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.525727877855276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4220842558852698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6090522110880899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2543277482954818, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1806987563835274, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.035475874423274156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5420150788391616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685941250280339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9963164382926916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3248732145679165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5623215457903321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.299992905306589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2343935952228295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.271396049922191, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0090083768771279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8982787473512459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9255490951728831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.110329648893515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7148880387526838, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2851290009857952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1646378457138495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2988678490107131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24607752556107926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1806987563835274, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4723841205933823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.181743295022631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9443684726201655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0938287185778361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4587700491620286, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7118274990396212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3432100453663671, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4708115567548465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.317628219109861, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.47524271117541045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4723841205933823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0735796952873535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.933237580353273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.181743295022631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9443684726201655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0938287185778361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4587700491620286, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9228117230671766, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3432100453663671, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4708115567548465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3043709663631842, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6892563282685085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8001546283361145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5264937196584087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6597676471521037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2532934900534043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1082419537333528, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1607453331881528, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.5046825567800624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.872993664900006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7118274990396212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.39686020693671664, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13752339914520387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14468614256908396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5296350809752322, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3072009121974002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5236122950410707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4723841205933823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.007601245912833399, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6597676471521037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46507397287714525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1251059636854555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.181743295022631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9443684726201655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0938287185778361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.107015804812849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.04723990951923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5821241545463933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.748803702818777, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06648307005675624, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9991718503857412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5296350809752322, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3072009121974002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044503160737797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.734487223666489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6764259890837656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4152734663148002, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0265871076282056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1111938323622805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5340035227646456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.947427670505117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2647105976525643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1443561712303587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4843951463836906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22813488342674423, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3072009121974002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6089701015235829, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.248037917710436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1114206568589569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5305941098624102, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9115940820499097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4541928419395975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.5254770633573744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2514244738097298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.872993664900006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2647105976525643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8884664699099241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4843951463836906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5296350809752322, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3393474747710543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4723841205933823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22220728957997132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06909475888690819, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9443684726201655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0938287185778361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.68458881502141, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5279501924182437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2647105976525643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8111581915275594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4708115567548465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.317628219109861, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0791915338678875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6921956121149195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6956004596922445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1825292588608836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.117779051226763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.509618219298444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4541928419395975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.220509736674296, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4587700491620286, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2647105976525643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9266976801488487, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3432100453663671, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4843951463836906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22813488342674423, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3072009121974002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044503160737797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.56270841106061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7465942094569727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06909475888690819, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9115940820499097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7381209545227352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1142538620126534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2647105976525643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8884664699099241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4843951463836906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22813488342674423, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5138484402668202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.991448912849308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8001546283361145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44018053630139165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.328550307381673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08281086505458268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2057376115905045, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8107039468844014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.918653196638839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2514244738097298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.872993664900006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7118274990396212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9024527269676514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06648307005675624, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.906375032728945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5296350809752322, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3072009121974002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044503160737797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5855048577188677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38908309307785105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02365997249216264, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4090652050384886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7952240210367042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.045979321708929044, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4224979483661717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8884664699099241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4843951463836906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22813488342674423, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3072009121974002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8449845206249664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10094446687979125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06909475888690819, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.034393058792038, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4541928419395975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.947427670505117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7118274990396212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.298829213460414, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4843951463836906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22813488342674423, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4723841205933823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6551870531656621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.181743295022631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9443684726201655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.452205243785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4665306229428836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4587700491620286, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7118274990396212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3432100453663671, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.48061142370275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1868489041560748, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.904254116976706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5986151360328293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3779161860813427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1967366465497251, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.389922369513941, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3547292730214338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48126727999159075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.24716946143944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8880456101193885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.904254116976706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22439063250601227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3779161860813427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1967366465497251, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.389922369513941, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3547292730214338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48126727999159075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31417536055330286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.524758337078449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13549172447101554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8014717443859671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.469290946182774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0730039213232163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4000511369446025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7364378114431898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.640744578036972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9970754171652225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.472561446374059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5950615397057399, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41627734558997653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9982056278879758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.302757135115942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16270994858294574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2846815151924811, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2005544511619297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7087003314959475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.2148169621638525, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.256678574781532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3644405582054921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5933157016061557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8922979730289664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.188314824530612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08026572764813333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.344075589732858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5702496958097947, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9555091629639071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12277143177209499, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2803668551483773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8188303837238693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3644405582054921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5279690470948427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.904254116976706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08026572764813333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.344075589732858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29655381486902743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5702496958097947, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7260049636232, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48126727999159075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12277143177209499, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3641588174153325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0577256468518257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3644405582054921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7361123201222575, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08026572764813333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.344075589732858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6679732330210102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1113631401003867, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0253069414639793, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9545493145617336, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9555091629639071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12277143177209499, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.1105073472258997, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5187442599924732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3644405582054921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3064894527952897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1828814312264875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9868201320840253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44616261393519974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.344075589732858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6679732330210102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20025638243906174, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5702496958097947, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9555091629639071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9203648230740562, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8014717443859671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3649547010416003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4000511369446025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7364378114431898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9970754171652225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.902269713781715, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6679732330210102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41627734558997653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5548713617624962, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.819409646055326, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2846815151924811, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33483711074466427, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.7919266593592815, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1571952325227441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.583880873760683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2188432228499413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.904254116976706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8970996119459316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1039375886586575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5986151360328293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.053939625655176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1967366465497251, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.389922369513941, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6262663024251012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3547292730214338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48126727999159075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.1381338821239018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.062456164142727, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5187442599924732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4317236182158901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3230993196199123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08026572764813333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.344075589732858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6679732330210102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6364343341767786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5702496958097947, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9555091629639071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12277143177209499, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.2418093183986008, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.524758337078449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6810034762165401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7165565340035092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4000511369446025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4296684448306873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07248423459373254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3779161860813427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6679732330210102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18057669816457725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8933052835683981, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3547292730214338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7535595463382299, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2846815151924811, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.090852550784671, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.904254116976706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.775636171405617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5986151360328293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.035251836247372, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1967366465497251, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6515732728592487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.389922369513941, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.415041064184556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3547292730214338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48126727999159075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08098275630064172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.904254116976706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5986151360328293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.023273586628887, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1967366465497251, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.389922369513941, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8401724908703991, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3547292730214338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.35304122534697413, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0877459425854787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972149852782839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5916504744437583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.469367832866694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.183693756845518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7364378114431898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9970754171652225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.624758843940103, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7113341740879341, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9982056278879758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3547292730214338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4976649849542989, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48126727999159075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.1470401138056308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.090852550784671, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.022700807088371966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.469290946182774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.534223747846962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4000511369446025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7364378114431898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8753673996386061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5986151360328293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8199071086361873, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6679732330210102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41627734558997653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3519981287821152, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3547292730214338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6814619090608751, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2846815151924811, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33483711074466427, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.090852550784671, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3644405582054921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0730039213232163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9970754171652225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.344075589732858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6679732330210102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9982056278879758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.302757135115942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8630023650243475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2846815151924811, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.027618160482414403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.090852550784671, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4587958940105065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.007761466896447411, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4108750557896135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.904254116976706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3596262225247426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7290144271377534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9970754171652225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3779161860813427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6679732330210102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41627734558997653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8252600143057292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.302757135115942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4976649849542989, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48126727999159075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33483711074466427, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8258509502150742, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.789775397531133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6666192120365657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5206818951020311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.256913995663167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2083771505072907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9097776642209365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.760848739130402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5133721927942327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6907852075961245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.37207981168376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20221307253234222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5299558234913342, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8142754658573685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21650742059483197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5986811506820273, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.789775397531133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6666192120365657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.039760556038982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.265319463110233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4042725776756786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9097776642209365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.815554165950443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22612721478165304, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6907852075961245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.37207981168376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20221307253234222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5299558234913342, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.202835285379471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21650742059483197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09515713276262794, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.372396143007548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.789775397531133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5719597746642653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5206818951020311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3155441146837665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4042725776756786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4148158064604095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.815554165950443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22612721478165304, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22027288912788556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.2188591134418125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20221307253234222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5299558234913342, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3805526215439654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21650742059483197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0880800117584146, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7149396108467071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09652518961586476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15474903137481508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5206818951020311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8699656300163623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1349577930316164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8806512994225097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.760848739130402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6193833684257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15511732274401557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.26846746335141713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.06826152748268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0998845381466712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7043850796651863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3875720155865796, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8023946145306575, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3943104386032698, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.202014794536705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058489913650542, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.789775397531133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5360951276958611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5206818951020311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.256913995663167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4042725776756786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8806512994225097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.815554165950443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15511732274401557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.26846746335141713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.06826152748268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0998845381466712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3875720155865796, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.032266561304173, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10162254862742626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4403526873296928, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058489913650542, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7149396108467071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8528787409026972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15474903137481508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.620421766554158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5887087521145644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.801734607151659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8806512994225097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.760848739130402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8504065718684946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15511732274401557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.012040728469877027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.06826152748268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0998845381466712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.241200414613499, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0721176087980915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8023946145306575, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7464631974770131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0779228660504847, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058489913650542, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8533787715960509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6666192120365657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5206818951020311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.256913995663167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2805257810955673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8140929784110792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09821034925784322, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.815554165950443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22612721478165304, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6907852075961245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.37207981168376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20221307253234222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2219764683009542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.794719542464165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8142754658573685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9939790261792627, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5986811506820273, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7840682464127866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.789775397531133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6666192120365657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5206818951020311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.256913995663167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2083771505072907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8922128413950914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8890836039256198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.760848739130402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6537675717529211, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5133721927942327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6907852075961245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.37207981168376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20221307253234222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5299558234913342, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8142754658573685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21650742059483197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5986811506820273, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7149396108467071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7336217293567923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3725773623668901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5206818951020311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8699656300163623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1349577930316164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.802036681348575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.760848739130402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15511732274401557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.26846746335141713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.06826152748268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0998845381466712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3875720155865796, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8208165859161525, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7464631974770131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058489913650542, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7149396108467071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8528787409026972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6718090372171103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5206818951020311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.244618709184572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1349577930316164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7745088313765847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8806512994225097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2317611916928812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15511732274401557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.26846746335141713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.06826152748268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45139942001721534, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3875720155865796, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8023946145306575, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5831698629637958, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058489913650542, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3002503502243634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8528787409026972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15474903137481508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5747845237877012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8699656300163623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2083771505072907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.250445624851523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.760848739130402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5133721927942327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.26846746335141713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.37207981168376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0998845381466712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7383978320188511, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2289182209959773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7464631974770131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5986811506820273, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.789775397531133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15474903137481508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5206818951020311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.256913995663167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2083771505072907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8806512994225097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5341434692228746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5133721927942327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.26846746335141713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.6950571159199392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16635968144534888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3049356926435824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3875720155865796, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8023946145306575, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21650742059483197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058489913650542, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7149396108467071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.789775397531133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15474903137481508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5206818951020311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8699656300163623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2083771505072907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6598209267258275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8806512994225097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0583813886123115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15511732274401557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19827846275770122, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.06826152748268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3831138463851178, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5299558234913342, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8142754658573685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7455897808974719, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5986811506820273, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9861964865784305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.789775397531133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6666192120365657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5206818951020311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.256913995663167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.50249279769996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17520847179354027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9097776642209365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.760848739130402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5133721927942327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6907852075961245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.37207981168376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20221307253234222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.878747316576895, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1424631514267491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8142754658573685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24407715284510312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6263210481640316, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7149396108467071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8528787409026972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15474903137481508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5206818951020311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.256913995663167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6846120730700085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8060243856849871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8112206087780667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.760848739130402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15511732274401557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6612924189583744, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.37207981168376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0998845381466712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8307768770400492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6006758377582435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8142754658573685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21650742059483197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3523310367852144, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.197880815058375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6666192120365657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7730192001056122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.256913995663167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4042725776756786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8590479964836808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9097776642209365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.815554165950443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6942875384477376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7230153785585852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.18384736305874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20221307253234222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8848759903534171, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5299558234913342, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8542289652952326, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6927319718656251, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0880800117584146, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0567112295296526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9633266792830224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11249251653857795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07132652254001554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.01738642774379623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05876557639774416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8708241360205725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.653852860901671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.062257859637662616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8010527830748897, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3014885597314634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.200156283619837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7819808309652114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9253437374926872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7212403175134168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.014332495949919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12487820037090547, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6044033143796013, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.111319355695497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6779008115825785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20331228483618558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2784490168514178, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7049639356469596, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6063237581604053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8010527830748897, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0567112295296526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23173041661616356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3964954652447634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9633266792830224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11249251653857795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07132652254001554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1707293619991543, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3689099735823542, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20331228483618558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.573373244912597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2262691569355781, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6063237581604053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8010527830748897, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0567112295296526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.200156283619837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5436663456203243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9633266792830224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4799191122992729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6341088363904852, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.01738642774379623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6990972336500925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8708241360205725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3698061899763452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.062257859637662616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.990820154286542, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3014885597314634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5437579544473616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2257908307772665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9534956736197864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1507891655259733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24436938342078057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6044033143796013, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4145264428364531, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6779008115825785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20331228483618558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9388863755840877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07838933896397443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.062257859637662616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6063237581604053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8010527830748897, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.251330743074434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.256325827382386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7798734552967121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11249251653857795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07132652254001554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3605715289934563, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10742586318186562, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6779008115825785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8708241360205725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.653852860901671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6994656873201568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6063237581604053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8010527830748897, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3014885597314634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.688621340305144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.200156283619837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4645579675838374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9633266792830224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8155269583490414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1803486115978488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6044033143796013, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.34201938151028477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.556539472919108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.011274024731988908, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.527310855353429, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11267008676136528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.062257859637662616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13307946293467365, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9551995035615843, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2025914555544017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9927580919828043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5479850108000792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11249251653857795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07132652254001554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.01738642774379623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3029577596025994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8708241360205725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.653852860901671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.062257859637662616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34086342157800337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8010527830748897, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3014885597314634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.200156283619837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9253437374926872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7212403175134168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.014332495949919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07132652254001554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29758788066286634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05426380086651661, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6779008115825785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20331228483618558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2784490168514178, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15290290002041274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3062399763185342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6063237581604053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3599276609926074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.984656847251332, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3014885597314634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48689117757051786, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9391858203366326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9421452537535149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5436663456203243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9633266792830224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8155269583490414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1803486115978488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7827616211917267, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30223792127225907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6990972336500925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6028808554308065, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.527310855353429, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.715797702416908, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.062257859637662616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9551995035615843, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3014885597314634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8108255049779276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5857578121988178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.200156283619837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2509987512281233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3355803195515783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7925829424920312, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8155269583490414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1031334888634856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6044033143796013, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05426380086651661, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4528393228493639, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5527753168441876, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2784490168514178, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6994656873201568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8621176594341904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0225274297068667, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9462604752905017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.200156283619837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1555476728162852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9253437374926872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7212403175134168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7400525183548257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3770399289048938, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6044033143796013, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05426380086651661, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.260900485339349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0486072734118697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6139244470289842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5211905683429543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6063237581604053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8010527830748897, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8952211621418837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0691683476237612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.396841064181006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7708844890785483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.594774717656964, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.112641486259336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4614109116765173, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15885672137569973, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45094059214957266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12079338246751714, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32343653123079696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6481484743571526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.824946407970014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.558365182040234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.14385286832735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4337303642026993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22699596413418113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0910696253947303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4747881937585372, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9099056191453765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20458104546703137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.915102441968598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.544579068630712, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9007287778030326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.852041083112411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7795819713374674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0401629673882162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.14385286832735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4337303642026993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22699596413418113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0910696253947303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4747881937585372, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9099056191453765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20458104546703137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7866538751675844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.915102441968598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.544579068630712, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.794823241289674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.725524190777221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.438130658624485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28829913387426354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1356358768556203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.141870224046656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9607785940466327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22699596413418113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5952509095038303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5510469091390184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4747881937585372, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.219477405047053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.57859250685427, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40143522546929433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.544579068630712, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7638358812600445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0691683476237612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.396841064181006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7708844890785483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5857606843344848, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0910696253947303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5589369139803484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4614109116765173, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20458104546703137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5070122670552683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.915102441968598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.544579068630712, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39936421604693373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.900853674896348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.686026308103328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6931929648199193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.312982995705662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6370097213949073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1356358768556203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3266985993191003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4353089027628696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22699596413418113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5510469091390184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.425476712238011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.219477405047053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.007958175911175897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1357765952133756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5980810909731769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3627823340235892, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9126148637296698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.586113164117986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.613749345095939, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10344221862945546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8235180996993483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1356358768556203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3266985993191003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4353089027628696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22699596413418113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10733024382109868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5510469091390184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6122801479413862, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.219477405047053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0653379675983565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1357765952133756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3665638394155114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.544579068630712, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0839291354337837, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.38964644331781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1787140168097423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0025152378571507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.14385286832735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4337303642026993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22699596413418113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0910696253947303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4747881937585372, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9099056191453765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20458104546703137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.915102441968598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.544579068630712, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.725524190777221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.536677214624003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5227883685996155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.915893708562646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9503414251388735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0945501060372964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10294697494684901, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22699596413418113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0910696253947303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4747881937585372, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.184655121029392, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.007958175911175897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1357765952133756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3665638394155114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5748854952148732, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9126148637296698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.586113164117986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7224356597623882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1356358768556203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0691683476237612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2826284902127106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17901360863920263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.594774717656964, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10302210689491598, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3402776933627396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.511678337646438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1357765952133756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3665638394155114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2558168384194826, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.586113164117986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6931929648199193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3537037525682165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.687713917954363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.14385286832735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4337303642026993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22699596413418113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9525454978302513, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0918525404434631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.355786812068868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.727315887261736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.007958175911175897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24609089082058144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.915102441968598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.544579068630712, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4580981234582535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29264518178986976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.7478295573523965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.040878462538731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3266985993191003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4337303642026993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22699596413418113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4638927749596953, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4747881937585372, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.219477405047053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20458104546703137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.915102441968598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.544579068630712, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.521948644717105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.586113164117986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5512625614725308, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8952211621418837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16789642086604556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9940364216002533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3266985993191003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4353089027628696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7708844890785483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.594774717656964, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.112641486259336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4614109116765173, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.007958175911175897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5233178658777566, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.544579068630712, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9126148637296698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.586113164117986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4931343826283285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4337881731316409, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.14385286832735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4337303642026993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7773424411711254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5510469091390184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4747881937585372, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.619666993215993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6212792122563582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47334892560022995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.544579068630712, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9408985766268252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7650344182779347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15146169984922753, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.644469549033923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0691683476237612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.396841064181006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7708844890785483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5952844834890364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6914392772637767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.929427088475539, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3071724183072018, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6118100670040364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45094059214957266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22913531596637976, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9941328946028063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8952211621418837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.537988402582936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.14385286832735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.396841064181006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7708844890785483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09769240666844808, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.594774717656964, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.112641486259336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4614109116765173, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20458104546703137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45094059214957266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12079338246751714, enabled: true}
species:
  - id: 67
    best_fitness: 10
    last_improved: 86
    created: 59
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015]
    representative:
      id: 9902
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2851761591764368, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.1759652325928926, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.640752562160507, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.24398716858947933, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9122374822542123, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.100341742809889, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.8551210942466438, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.9101434643361728, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.3079915238553127, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.34861032881847154, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.7015299172695912, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.487842239330131, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.4383114810508677, enabled: true}
  - id: 86
    best_fitness: 10
    last_improved: 86
    created: 73
    members: [10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025]
    representative:
      id: 9915
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7123695240084087, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.05503231225150177, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7685941250280339, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1796108897606459, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.3248732145679165, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5625051831164172, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.185460507678131, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.357188599552235, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 6.580776079455086, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0090083768771279, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.48694315644062713, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9255490951728831, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.2131509165264787, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6193303336602413, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.45115180626194906, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.1646378457138495, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2988678490107131, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7880675057274638, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.1806987563835274, enabled: true}
  - id: 103
    best_fitness: 10
    last_improved: 87
    created: 86
    members: [10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038]
    representative:
      id: 9940
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3072009121974002, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.34015046941882643, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.026299029878624203, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.8001546283361145, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7835735299758286, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.1172870790487432, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.407909573379659, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.1569980559366202, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.9278484525973125, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.305519100402274, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.872993664900006, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.7118274990396212, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6111542958510698, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.4708115567548465, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.433604972859445, enabled: true}
  - id: 104
    best_fitness: 10
    last_improved: 89
    created: 87
    members: [10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055]
    representative:
      id: 9950
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3644405582054921, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.974476034301399, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.24390604731126664, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5986151360328293, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.3779161860813427, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6679732330210102, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.313459276019217, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.38703383585394, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9555091629639071, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.9116706731618067, enabled: true}
  - id: 107
    best_fitness: 10
    last_improved: 93
    created: 89
    members: [10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071]
    representative:
      id: 9968
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.789775397531133, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6666192120365657, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.5206818951020311, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.256913995663167, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4042725776756786, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.9097776642209365, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.815554165950443, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.22612721478165304, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6907852075961245, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.37207981168376, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.20221307253234222, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5299558234913342, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.8142754658573685, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.21650742059483197, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0880800117584146, enabled: true}
  - id: 112
    best_fitness: 10
    last_improved: 92
    created: 91
    members: [10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083]
    representative:
      id: 9981
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.068333509013015, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.2789064729340254, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.19415585741298425, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.014332495949919, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.07132652254001554, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7170860336927444, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.05426380086651661, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.05876557639774416, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9319895618097386, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.2784490168514178, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6994656873201568, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2811041427287021, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.741868023058368, enabled: true}
  - id: 113
    best_fitness: 10
    last_improved: 98
    created: 92
    members: [10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9995
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8205110042382167, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.94891930021773, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9006410093692575, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.396841064181006, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.007571401137309863, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.594774717656964, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.112641486259336, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.957632639912952, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.15885672137569973, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3399821754077303, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7180796096098789, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.12079338246751714, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 431
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2355505754361853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5365439441565147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.592859426695902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8800518872469746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2165397148782524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4967805230519917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.218712934008646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6978845763633381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7022242985191711, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7743278425158215, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39051313874697335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49961496873653743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0438589156679907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7448830249910341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41886713811221865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33253592099003493, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7194469894686114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3147761127722533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9663209413044969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7704940736641765, enabled: true}
history:
  - [0, 4.139190684030821, 0.06879965426193829, 0.43882132861431694, 0, 33, 3, 6, 20, 0]
  - [1, 9.504070672039015, 0.35384800258527815, 1.5129911095025723, 0, 102, 3, 6, 20, 0]
  - [2, 9.504070672039015, 0.5946728309401128, 1.683299718036752, 0, 200, 5, 6, 20, 0]
  - [3, 9.726555610494852, 1.08598499673747, 2.0401293660867443, 0, 381, 8, 6, 20, 0]
  - [4, 10, 1.6747247367309845, 2.393937416331109, 0, 431, 6, 6, 20, 0]
  - [5, 10, 1.7381018518715377, 2.4450740270057723, 0, 500, 7, 6, 20, 0]
  - [6, 10, 2.326655278652847, 2.550389992000865, 0, 600, 7, 6, 20, 0]
  - [7, 10, 2.6046149429463115, 3.079379179032091, 0, 709, 8, 6, 20, 0]
  - [8, 10, 2.9098442451893116, 3.22255165279305, 0, 800, 10, 6, 20, 0]
  - [9, 10, 2.5925505561237343, 3.1324709182684423, 0, 909, 8, 6, 20, 0]
  - [10, 10, 2.9056086110746464, 3.308259102931997, 0, 1000, 8, 6, 20, 0]
  - [11, 10, 3.132242143919254, 3.6560368139855393, 0, 1113, 8, 6, 20, 0]
  - [12, 10, 3.3007104647939376, 3.4205241309817045, 0, 1212, 9, 6, 20, 0]
  - [13, 10, 3.8490756095266727, 3.892242798787341, 0, 1309, 8, 6, 20, 0]
  - [14, 10, 3.222191478502001, 3.7893553741596344, 0, 1400, 8, 6, 20, 0]
  - [15, 10, 3.4191298225597473, 3.5735661141284862, 0, 1500, 8, 6, 20, 0]
  - [16, 10, 2.9584569159087564, 3.5995926693843545, 0, 1600, 8, 6, 20, 0]
  - [17, 10, 3.8419212014208517, 3.7726713843155304, 0, 1700, 7, 6, 20, 0]
  - [18, 10, 3.525187884371265, 3.5364799170522394, 0, 1800, 7, 6, 20, 0]
  - [19, 10, 2.956952187686352, 3.4524768722001857, 0, 1900, 8, 6, 20, 0]
  - [20, 10, 3.2162677940156255, 3.447869452158195, 0, 2000, 8, 6, 20, 0]
  - [21, 10, 2.8504480186068673, 3.336666141477651, 0, 2100, 6, 6, 20, 0]
  - [22, 10, 2.961693674848557, 3.499775544921541, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 2.5709763812371462, 3.2888055176660913, 0, 2300, 7, 6, 20, 0]
  - [24, 10, 2.3102591056156374, 3.1153611775448242, 0, 2400, 7, 6, 20, 0]
  - [25, 10, 2.5255453272577935, 2.9017419019438138, 0, 2500, 9, 6, 20, 0]
  - [26, 10, 3.187539598674004, 3.379429548116132, 0, 2600, 7, 6, 20, 0]
  - [27, 10, 3.3099660450542645, 3.5464967822268605, 0, 2700, 8, 6, 20, 0]
  - [28, 10, 2.7714937472634262, 3.354546666897117, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 3.765748800139635, 3.924545682901844, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 3.954972374554855, 3.5907479683753105, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 3.7385675600108628, 3.8752486623177855, 0, 3100, 4, 6, 20, 0]
  - [32, 10, 3.388446790799609, 3.7189997129867876, 0, 3200, 5, 6, 20, 0]
  - [33, 10, 3.4005117230880355, 3.7106095553513843, 0, 3300, 5, 6, 20, 0]
  - [34, 10, 3.6300236344655046, 3.516131527737612, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 3.1850310799044594, 3.142346402765051, 0, 3500, 10, 6, 20, 0]
  - [36, 10, 3.112264142327486, 3.2264915504185687, 0, 3600, 8, 6, 20.01, 0.01]
  - [37, 10, 3.295602787648246, 3.545719082672515, 0, 3700, 8, 6, 20, 0]
  - [38, 10, 3.633919274204888, 3.5428182418464145, 0, 3800, 9, 6, 20, 0]
  - [39, 10, 4.108087235106544, 3.7655699615585627, 0, 3900, 10, 6, 20, 0]
  - [40, 10, 3.1149305475651903, 3.45996815454775, 0, 4000, 9, 6, 20, 0]
  - [41, 10, 3.4776082425093904, 3.6458371758036368, 0, 4100, 10, 6, 20, 0]
  - [42, 10, 3.493941189351476, 3.532845964942853, 0, 4200, 9, 6, 20, 0]
  - [43, 10, 2.5196411116881894, 3.1008040080106687, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 3.5580992315258477, 3.695968574264545, 0, 4400, 9, 6, 20, 0]
  - [45, 10, 2.536358210275813, 3.2556451722299986, 0, 4500, 10, 6, 20, 0]
  - [46, 10, 3.0463367327463335, 3.5135047788306775, 0, 4600, 8, 6, 20, 0]
  - [47, 10, 2.9025835437312764, 3.3650952606099107, 0, 4700, 9, 6, 20, 0]
  - [48, 10, 3.6903805595579477, 3.5697276958058115, 0, 4800, 9, 6, 20, 0]
  - [49, 10, 3.4690638404634058, 3.602238842920067, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 2.8992600039533722, 3.534623802003335, 0, 5000, 10, 6, 20, 0]
  - [51, 10, 2.937782450127847, 3.4427168285958194, 0, 5100, 10, 6, 20, 0]
  - [52, 10, 3.0310549310332617, 3.335053729267647, 0, 5200, 10, 6, 20, 0]
  - [53, 10, 3.0454260414375898, 3.43912661823437, 0, 5300, 7, 6, 20, 0]
  - [54, 10, 2.8217543887756382, 3.445986046484722, 0, 5400, 9, 6, 20, 0]
  - [55, 10, 3.0155926313577748, 3.2229535055177982, 0, 5529, 9, 6, 20, 0]
  - [56, 10, 3.4033467710322167, 3.58282034774091, 0, 5612, 9, 6, 20, 0]
  - [57, 10, 2.982994368824698, 3.416944130980631, 0, 5711, 7, 6, 20, 0]
  - [58, 10, 2.830205730741011, 3.460289358305044, 0, 5816, 8, 6, 20, 0]
  - [59, 10, 3.399198645116185, 3.296151502046644, 0, 5914, 12, 6, 20, 0]
  - [60, 10, 3.3357736868724497, 3.5306515161962335, 0, 6002, 11, 6, 20, 0]
  - [61, 10, 3.6194960786897483, 3.8114547194773443, 0, 6100, 11, 6, 20, 0]
  - [62, 10, 3.014108590264348, 3.353424007057047, 0, 6200, 11, 6, 20, 0]
  - [63, 10, 3.0751754779370013, 3.2834012473410437, 0, 6300, 10, 6, 20, 0]
  - [64, 10, 3.9923434473476647, 3.6530619046668433, 0, 6400, 10, 6, 20, 0]
  - [65, 10, 3.019486178994665, 3.4154786939414463, 0, 6512, 11, 6, 20, 0]
  - [66, 10, 2.8504718189727414, 3.2101632333227466, 0, 6600, 10, 6, 20, 0]
  - [67, 10, 2.720919486864064, 3.1112363886103926, 0, 6700, 11, 6, 20, 0]
  - [68, 10, 3.3072769850725114, 3.568213461454857, 0, 6810, 10, 6, 20, 0]
  - [69, 10, 3.7836170971174967, 3.6996106673612084, 0, 6909, 10, 6, 20.01, 0.01]
  - [70, 10, 4.172107247611547, 3.8046091426372475, 0, 7006, 9, 6, 20, 0]
  - [71, 10, 4.203973470809972, 3.8626786206640795, 0, 7108, 11, 6, 20, 0]
  - [72, 10, 3.313168999883284, 3.5297171439458306, 0, 7216, 10, 6, 20, 0]
  - [73, 10, 4.007822418119154, 3.43818488186901, 0, 7310, 12, 6, 20, 0]
  - [74, 10, 3.541525205390205, 3.5492959741772987, 0, 7408, 15, 6, 20, 0]
  - [75, 10, 3.6770821003806566, 3.630632641178737, 0, 7510, 15, 6, 20, 0]
  - [76, 10, 4.358071535967543, 3.9410412949084743, 0, 7600, 13, 6, 20, 0]
  - [77, 10, 3.893141280570846, 3.724276186970442, 0, 7703, 11, 6, 20, 0]
  - [78, 10, 3.955621157880888, 3.765050883753662, 0, 7800, 11, 6, 20, 0]
  - [79, 10, 3.793207346334108, 3.808335184298541, 0, 7900, 12, 6, 20, 0]
  - [80, 10, 3.902247155844208, 3.723799888808164, 0, 8000, 11, 6, 20, 0]
  - [81, 10, 3.502507305532256, 3.5668550871868803, 0, 8100, 11, 6, 20, 0]
  - [82, 10, 3.8233071912000414, 3.79229558450491, 0, 8200, 12, 6, 20, 0]
  - [83, 10, 3.428274306904872, 3.554065835289515, 0, 8300, 12, 6, 20, 0]
  - [84, 10, 4.374918559363769, 4.10625048784031, 0, 8400, 12, 6, 20, 0]
  - [85, 10, 4.327186640132476, 3.8547360455411597, 0, 8500, 10, 6, 20, 0]
  - [86, 10, 3.8789037551399264, 3.785212258104104, 0, 8600, 10, 6, 20, 0]
  - [87, 10, 4.161295267620455, 3.804048351066687, 0, 8700, 11, 6, 20, 0]
  - [88, 10, 4.106657062521014, 3.8362374294200845, 0, 8800, 11, 6, 20, 0]
  - [89, 10, 4.272245418818442, 3.9129372147227963, 0, 8900, 15, 6, 20, 0]
  - [90, 10, 3.255270094287539, 3.457096205583501, 0, 9007, 10, 6, 20, 0]
  - [91, 10, 3.6877116865825315, 3.7005666809100553, 0, 9100, 11, 6, 20, 0]
  - [92, 10, 3.9155124526846596, 3.6601144957493466, 0, 9200, 11, 6, 20, 0]
  - [93, 10, 3.8625974339865246, 3.7275132222541623, 0, 9300, 10, 6, 20, 0]
  - [94, 10, 4.67741486941729, 3.9700162207588745, 0, 9400, 11, 6, 20, 0]
  - [95, 10, 4.226780087559819, 3.7951910483809352, 0, 9500, 10, 6, 20.01, 0.01]
  - [96, 10, 3.568811301473234, 3.730905226975336, 0, 9600, 10, 6, 20, 0]
  - [97, 10, 4.507358829093982, 4.033566298194124, 0, 9700, 10, 6, 20, 0]
  - [98, 10, 4.391657515245924, 3.765116103412843, 0, 9800, 10, 6, 20, 0]
  - [99, 10, 4.734824446727561, 3.7815967736267315, 0, 9900, 8, 6, 20, 0]
# checksum fnv1a64 2b3a76c726b9e2fe
