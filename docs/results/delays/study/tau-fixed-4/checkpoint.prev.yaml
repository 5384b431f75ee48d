taugait_checkpoint: 1
generation: 16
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

rng: 672850805052339074 18220436861326504058 6516596874859904098 15629279877909503500 5556709968183083905 13455825658655029770 2729381311535655638 14305398505534673988 11385685929960397955 2702809993110088881 7533948845032131530 14969103277318414844 9616165341642638794 6652703706493154384 15385096696984543296 10345316418429708730 8626247304589329605 11060573303600893252 14622782361700260024 4596974441393731764 9362072842583353204 9254705782817229588 1072075412404228468 14573499092325687861 11867669906176815963 13332954319229155482 11896134326362331420 4449833500685459560 18212778384790363339 867031839228956168 15017139229688337048 16785416622694808947 5450794745414271107 4678710524235228181 631090478504854865 6820320912229488132 6223512229838748130 13605596892821407077 9399413270974963248 14100753391692964512 8888529795534797498 2266205229676084258 2815868288907440739 13990065561082253412 17996742549479838944 9925006011925839807 3979025756431720616 4696030540862961645 18142069279292553827 11310739647883605587 123222189764840582 10277602511394246586 8757102889194587227 7182288576726618521 16635221052283793097 11966808643670256692 14901921894472182691 70255314843893217 12746964606920516195 4544322697879128705 6073746000385047073 10642470216908700332 15986783667394445296 2305929985029626732 8396668642828872743 211081434686288632 3629353937538608391 12270653983536693466 4679630937477430765 8832411585815167929 12009981949168298313 13454257254150558176 1390993759139330792 493426263432595024 9826933609559389459 14189528347979287534 1807067681019934508 3585924171356206579 2545687337859810679 13670983540466117694 2988996752880777624 16040943841257005040 5791355870939442984 2736676833498230238 16275858471444066848 9229780157856509374 13652235016146725162 2150531199017192096 13573346649370255121 6043839728463296644 7861843211202746190 3586766717865098674 4954810133821415253 16823552420455729991 4862020243311556880 1559676451985114535 15973853280005532737 16375319916888678350 9489865727020114914 11527951763116998047 357587183611380780 14478991996496736675 13480597062843789813 1469030721077703339 13193510217252234674 6394660587399386004 10264707671378738409 5115478691629876432 2340221910766895009 7623744068443831279 9097875723664266678 18109307161132129964 14927913695903271544 9674805485521414199 1749635702539008036 4093486026794133074 17588106725071189064 11512585666760861961 8382578549431371832 14173526466464587737 10539069179574408499 7706217027882372030 12758858913089783455 13260808617565064218 8363997046847566108 18209520826897801882 12299454797833890743 3336911255822803254 12713967653629726546 16280621912726886599 5460811886031704414 7480308657260187389 7749421835786220956 16203443510890463117 3075441221890039330 6610991035573301816 5782260955576946652 14749934314415413542 17484660195235709124 18264538844496749301 12889316562771993288 3236836844586507034 17814796157962986290 6356394528603737416 3981235066654858464 7428712705946983811 1249484735003934091 1788895980981804670 6399189981572602387 11202435406143088099 11614513181170445845 1913118648010463537 929958668126197029 13814423347525768786 15500934660699358719 17434765972668028915 3333813294581797643 6241842420331277400 14925539717270463204 3708206413276772496 8241091195458804540 11923771955587832077 9758066530320476728 5396566181608465970 3237495262707544260 2972989255112238800 5291546438542228892 7273229470637653099 16974202054940478518 3313332779234900970 3255570093642947043 6276947338085180583 9570700499126739550 13302010349114684883 5755766634229916426 8835251461707578011 15808994848176463477 5016762538515606034 18294917671179549534 17231164353732523833 14392552840775599412 10039322805186318644 3312078733689035618 10761346179668930999 10827213838422970966 5215874330344491534 14219958396456123027 13036409598678362881 2738939876554437456 6092955968537898018 7069964234716583719 7446869195688768194 14292022677719649680 15792066423879514321 11968298701064173844 16673648599135416170 5193509154660624345 7064194593749030452 4927677930261927611 12295764531113944573 10661822745327765920 14289233220302055373 8347665181836115244 16697562675635182727 11120108579595600170 7186553985621037940 3932219057975810706 6952714305757226685 1411389017555946559 3593493115342484258 8357952983821029432 9493238078654974096 2204729854331606863 17535521400914082436 11598643827127254025 11781296895141774794 8323780693853797585 5311423846914429963 10639707702365005904 14167535391130601495 10323265728922313857 13433627988151191947 3832348762431704322 1040378722468083553 3295072062589647722 3202398081137748007 2719717828947178197 501384647756859127 3885836223852686318 6694740785322919032 5175832112275394206 3268450593567628232 1351816809991860022 5202411117177458545 14073301033083201003 18161971520070784782 11832135733755618084 185542829375899269 7377897938337871542 13850270168838581438 10894818215492262191 10795558350029724015 15211920577179108369 3247788839979737274 16550870744437369904 12807900351317974196 11843938545144651810 10024577073265619667 10028898099405406407 8383568692924711278 17040000711692253637 4698245402477871155 17658365055418588940 4355058317745550557 16519862001724549828 18118580546123328605 433615816429508314 16819993539788143930 14278277573165618591 4180069328462318799 17839466058942825110 10486444524225080421 17285868751461163818 16208548437847360053 10428643655807459168 6437988474029503437 10145159279683337246 16206575706574562775 12134293805104797019 5946176205509371584 1320324922543231566 8748010593257112923 1736025375200756744 14723036843157413816 7077101101330808353 1511637710923251021 6044722659326123890 12544864786272923837 8745234979366399494 2737805476630376658 15264564424634869367 17659982384983291338 10155136474885563008 9366631069467428646 1722216982696137572 10544498973256721231 15758885740932945770 14052817533089617593 16354896949571578932 1363347999756701181 220788638563345749 3917524817887911149 4237909520877064982 12088108471130578799 9176674841107557091 2494149311470241006 4672756975295399832 2359735494069067649 9750359604447695236 10878175420665541920 7320972946996427621 2960333512395166273 13403731171849856521 16266695405117029025 113157169727507627 1479712619311485765 12291307979122467454 14462671524593943056 15920681596310336401 4695781115303081312 5962687826921279720 16031225552116346418 55
next_genome_id: 1700
next_species_id: 31
threshold: 6
innovations:
  next_node: 9
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19]]
  splits: []
genomes:
  - id: 1600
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
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1601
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1673395812055947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.751928368037023, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05790702707739914, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1481591386917716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5568205132698888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5793599440624756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1988185465277712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8042235525414143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8620057644032444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6629905326954626, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6193361307695364, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5195533457906054, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8973124517784338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5761683078768922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30712421705194093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5229018999446013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.122056312736623, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9760331302814751, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5497861633776364, enabled: true}
  - id: 1602
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.510932596888609, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.030483499026271454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.018018889729689458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.638820695951907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05815339434188904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9245174173835258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.814191748902295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9796019601322369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8757326614458656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.082306510373092, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.526882863174158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1302758584209011, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.008839127589752804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.805965468735177, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2659186660686761, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2062051576335207, enabled: true}
  - id: 1603
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5958239463602909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2357201774795865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2828643594497322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5644631373097133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13734152012605919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5967189949378211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7773092484820068, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7919406889022713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5195533457906054, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8247610868941768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6010345841617453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4120494395648867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2453926173217979, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.011468012004644978, enabled: true}
  - id: 1604
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
  - id: 1605
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5958239463602909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2357201774795865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8269469917581066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2296711925879618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0586642681959266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19310864823356583, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6060692747402254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.403128990843737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11600826004949694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0721555007610411, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.32871427708814094, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3383336982686409, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1699239570783337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6147531366536634, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3613742671118535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2453926173217979, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12860158911817443, enabled: true}
  - id: 1606
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5958239463602909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4414178539675975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8269469917581066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21319051191136407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9675785137202606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48182983120618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4330647589610728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8553325179415529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8924045607534536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7858797421310345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40785757418289253, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6010345841617453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2289789005371334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2453926173217979, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.854342853965981, enabled: true}
  - id: 1607
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6365306500854759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4926209237766148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3101824127764605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5349036247329482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3216616608225775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3818791827811072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.011039982444057905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.30193698130385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.4827717374271994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13397993749061082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2757381143676275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47384681615927365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3482752789076789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7826296712985803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4676899569655255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8998350490942757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0380841620567685, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.82020958284653, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3544669894087371, enabled: true}
  - id: 1608
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0560372928157937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0927084715210416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9757627573452086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5349036247329482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3216616608225775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07885163175417115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7962162215206761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.009454377115669987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.007375538357784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1544290741249048, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5012902093161682, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.033329015616911, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3482752789076789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7826296712985803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4676899569655255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6013243501012625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9831844559167283, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0516807893469093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0771892756272533, enabled: true}
  - id: 1609
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25355030984242877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4926209237766148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3101824127764605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1222011502853406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8032406018573026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3818791827811072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.011039982444057905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0062607949718316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.4827717374271994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.004233677048450894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32979553913476667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47384681615927365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6061777513779467, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4169463044534634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2623411764256198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6804006087662733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9787434598939021, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5226780021270889, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43037025557316266, enabled: true}
  - id: 1610
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9418670318040094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7811072084160977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3101824127764605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5349036247329482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5277941078083442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3818791827811072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.011039982444057905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.67208279113872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.4827717374271994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22511122266702865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28019887937379007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47384681615927365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6061777513779467, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7826296712985803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5894999605243514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9246640526423642, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.747635864795529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26385569229091543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5226780021270889, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11869584867438018, enabled: true}
  - id: 1611
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0706932555226933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.67424963280448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9757627573452086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6455781350674934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3216616608225775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23863488768715452, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.011039982444057905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.67208279113872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.153274549192429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4171154334370588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4280253689404657, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36571351502614874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6061777513779467, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8325248387849923, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5894999605243514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.368928508855227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9291907423153556, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26385569229091543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7545430915657538, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9705871769692599, enabled: true}
  - id: 1612
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9593880648817528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11498198016501648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2871181112365182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0164076295965936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570766214496724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9178957850492935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30712421705194093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24820075429530497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3122065553707893, enabled: true}
  - id: 1613
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4083938835356959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.813937389084131, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11498198016501648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44518929800289664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2758667015177063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13539099545505218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570766214496724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3548291589918773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43073015090048156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7341456396724722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6196413144084687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2767163601420918, enabled: true}
  - id: 1614
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4663264087021042, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.984811177431209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2871181112365182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4019944025903914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08878632245159035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1026055136074717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08829719341608827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3042449918639249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30712421705194093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6556852906679977, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24820075429530497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0661368094603232, enabled: true}
  - id: 1615
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.459283403263867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1452335411678733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.984811177431209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0774366593814824, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21319051191136407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44518929800289664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4019944025903914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13539099545505218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1026055136074717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26247455458942315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3042449918639249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0502470866153928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7341456396724722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026962326691292227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0647944516498993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9122193602770382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.34718623876722043, enabled: true}
  - id: 1616
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5332744753767809, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9593880648817528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08898048761597879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.851210670683413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2871181112365182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0164076295965936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570766214496724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9178957850492935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2168311412211377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2675466783080127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30712421705194093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2550391332742494, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3122065553707893, enabled: true}
  - id: 1617
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41429012344734883, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6678100166120631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.984811177431209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21319051191136407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44518929800289664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0936943257620189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13539099545505218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1026055136074717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26247455458942315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.008703471473005986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8047423068015018, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6602454195885792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47866217354750873, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0647944516498993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9122193602770382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2767163601420918, enabled: true}
  - id: 1618
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.459283403263867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.948231696630658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5734788251533582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6172219917992785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21319051191136407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44518929800289664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47083055536332885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4019944025903914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570766214496724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9178957850492935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3042449918639249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7341456396724722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026962326691292227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0647944516498993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9122193602770382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2767163601420918, enabled: true}
  - id: 1619
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.459283403263867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1452335411678733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.984811177431209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21319051191136407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44518929800289664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4019944025903914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13539099545505218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1995811338060722, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5580783674807779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6915439906801382, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5470575465813634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0502470866153928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4448232062356766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7341456396724722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026962326691292227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0647944516498993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9122193602770382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6161690615856457, enabled: true}
  - id: 1620
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.459283403263867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.408382479075574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.984811177431209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6354214909026206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6780371012282954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44518929800289664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4019944025903914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18468897193910777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.439097026519538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6852596823751087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07552734804264996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17037489395893002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7341456396724722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23030913828906502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.930249576999014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1116799429484925, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29153384801952936, enabled: true}
  - id: 1621
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4749404388362131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1452335411678733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7190269210544191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4784111454033424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03594578413253474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44518929800289664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.216647260946077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13539099545505218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1026055136074717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26247455458942315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3042449918639249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4896186675143906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0502470866153928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7341456396724722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026962326691292227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0647944516498993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9122193602770382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2767163601420918, enabled: true}
  - id: 1622
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.459283403263867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11028060989511879, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1749501237918207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21319051191136407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44518929800289664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4019944025903914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13539099545505218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1026055136074717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26247455458942315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3042449918639249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0502470866153928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4233571210968563, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026962326691292227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0647944516498993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9122193602770382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2767163601420918, enabled: true}
  - id: 1623
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9593880648817528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11498198016501648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29048237505819047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3410703241366881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29824684482334934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0164076295965936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570766214496724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9178957850492935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38864257096171484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30712421705194093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24820075429530497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6389230094993184, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3122065553707893, enabled: true}
  - id: 1624
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9593880648817528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11498198016501648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.130177315142548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.194378823886807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0164076295965936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570766214496724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9178957850492935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5193558428685707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2552959962284433, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30712421705194093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2504209962262376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.44984803755215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0479776701828516, enabled: true}
  - id: 1625
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36888858518752277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1452335411678733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1043381159246444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.427882481059478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44518929800289664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5217159719609719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13539099545505218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1026055136074717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26247455458942315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3042449918639249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.084027231077789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7341456396724722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5672491747552957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.254437560439685, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9122193602770382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2767163601420918, enabled: true}
  - id: 1626
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1452335411678733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.984811177431209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21319051191136407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2871181112365182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1257174031851669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6966293598407187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26247455458942315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0502470866153928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41135822274140554, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7769971497939239, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24555284464753813, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24820075429530497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4420363657789176, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.011278376935949463, enabled: true}
  - id: 1627
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1452335411678733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11498198016501648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8063005090203056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169406746954723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3463306502089796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1887983960356374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0889336124423494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3214161055936022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26247455458942315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7805008622343679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9793630632516177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2092043332985654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0723188805696688, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24820075429530497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9122193602770382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3122065553707893, enabled: true}
  - id: 1628
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6459394973662246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4165187935760195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6051094850353138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5336651036416966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3760282106134644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44518929800289664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7536395692098944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0164076295965936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1026055136074717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9178957850492935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0502470866153928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42666191135680065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026962326691292227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0647944516498993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7635629943560129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13823903268364995, enabled: true}
  - id: 1629
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.018200831156242, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9593880648817528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11498198016501648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1090396184709643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21319051191136407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2871181112365182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7640691716173047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6339509963282297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26247455458942315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30712421705194093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4361589070941555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3122065553707893, enabled: true}
  - id: 1630
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9593880648817528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.984811177431209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.669993024730847, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1131731402706262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4019944025903914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13539099545505218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1026055136074717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6307366290694165, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0502470866153928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30712421705194093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026962326691292227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24820075429530497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2767163601420918, enabled: true}
  - id: 1631
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.459283403263867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1452335411678733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.984811177431209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1448062317626979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2871181112365182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019867691419312817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0164076295965936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13539099545505218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570766214496724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9178957850492935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2956055922120595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9957900749052853, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7341456396724722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026962326691292227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24820075429530497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9056678287400224, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2653074744169255, enabled: true}
  - id: 1632
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9593880648817528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11498198016501648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2871181112365182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0164076295965936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570766214496724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9178957850492935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5748541059371642, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5061936864737904, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24820075429530497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.361553838862471, enabled: true}
  - id: 1633
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.459283403263867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1452335411678733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.984811177431209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9017271797320585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21319051191136407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44518929800289664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0688048049257135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.001547831904018332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1026055136074717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26247455458942315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3042449918639249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5450012637151934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7515230648305454, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7341456396724722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026962326691292227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6143779919408079, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5653562402272296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5780523063683464, enabled: true}
  - id: 1634
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.459283403263867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9593880648817528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11498198016501648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2871181112365182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2650553903647584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.208686502684161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8022246553524348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1026055136074717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9178957850492935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3042449918639249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7835195297678517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24820075429530497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9122193602770382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2767163601420918, enabled: true}
  - id: 1635
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.459283403263867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1452335411678733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.984811177431209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6191368511558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7952826649092413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2939635979950777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7917947596123551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19459674577283353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1026055136074717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26247455458942315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3042449918639249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1367873693778705, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30712421705194093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026962326691292227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1897772898581316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9122193602770382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10381977445673102, enabled: true}
  - id: 1636
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.459283403263867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6328091348842542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0414050501981147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5619836655964112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21319051191136407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44518929800289664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.502077687515942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4019944025903914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4590945668875599, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1026055136074717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.49614186935831045, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3042449918639249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0502470866153928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7341456396724722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19774216907657638, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2477224592012006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9122193602770382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2767163601420918, enabled: true}
  - id: 1637
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6604640679336349, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9593880648817528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29328884161941277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8052417222169728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9053594315454607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4761077396242834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0164076295965936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570766214496724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9178957850492935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3194615919725587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8193946367574108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1258800555016294, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24820075429530497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3122065553707893, enabled: true}
  - id: 1638
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.459283403263867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1452335411678733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.984811177431209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06017119542955491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44518929800289664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3266165389003026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4019944025903914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.035777873493051615, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7630430199872924, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3042449918639249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0502470866153928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7341456396724722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6101274130521732, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4304575805003513, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2767163601420918, enabled: true}
  - id: 1639
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08649830748562837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.635631471390653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7306996667664127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9224989922098696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1640
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11241175351744592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0453383195485184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.322840077521232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134771865646305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3656705126823412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.390291673871075, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2864511362957175, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6930359078378023, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8476871955221996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1641
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10348862281832305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3398607635914214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4196054318046682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5415244217117945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8138186258988593, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.706167589674739, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6522017983044499, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3107807181282274, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8922067523132324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1642
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4526295515636162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29855757694650253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8334717399119944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44340493904759004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9803604149035827, enabled: true}
  - id: 1643
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1195182168895008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0911233135239138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0182843071334462, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5911314020856486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0437950476127904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2909772140929498, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08807010253128444, enabled: true}
  - id: 1644
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7071512202683701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8220118875833227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17774787022058458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.39565745424901744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5621768685383857, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.088234530215477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5450740321432632, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1645
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.029641589088773457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0035370359249285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7311334385518173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04219320340738936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8534669053367314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.569914039965982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48894095246441505, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0240234292493633, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1646
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24442891580711257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0573603954416364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.598912580803721, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.052113242123446965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5350178885554961, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2290684371751941, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1647
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3101714982227013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.03577474101541, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6310238819391423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6534667072304017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8602475066510191, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1648
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.696175842100351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6011234815540412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.430193750572005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6569264157152399, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7206532869053788, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2838815993466133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 8.55739636704822e-05, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.98427539388424, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1649
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.897734553062522, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.587119968834473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7232989355997713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7767601938872759, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2707483254896126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1164162409357275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0481727540739807, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1650
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1473453720695982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8125985074634068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.056029533337856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5489394842696106, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4188252183534285, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17569428422058186, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3013924405763317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9645640442961299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1257558676748367, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30591238517818886, enabled: true}
  - id: 1651
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.553835359295889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9124364257799169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7831933625201228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0024168462624088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20095844026047466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9908694084800849, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5264769545921496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1652
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40426146896539833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.309584129312504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7397842403895007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4349623877984916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7707270794099979, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.692771752913643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5057660171028169, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9333194637800601, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6292904482168776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3467167527699664, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3852947731377253, enabled: true}
  - id: 1653
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.489301425351247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5444186608887416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1654
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26866242868052226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.728500606785766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25425154082004836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1655
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.031196967210118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5596441024827716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.651894181687307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2305303312154476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20723977092451362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1656
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.075052187579268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2388144550256137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3263560796792584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9138550305378301, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.203874461740911, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6264740024920096, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1657
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.058391146721143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9204628009532958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9292916974779637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.521139763624919, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7611239768607746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1529183319553764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0719416365029208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34153097056732623, enabled: true}
  - id: 1658
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3200267266374109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9057950698767459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.48317742032182165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.951728296944532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0684099835469691, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1659
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7354950288930118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0321364088783047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7061348197744888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.124510054676663, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36130363105151775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2909039454188347, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1660
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.014912416158505339, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3263337368348984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4191039489361316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0577362069938858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3189023351459024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2265434164758734, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5841228105419458, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1661
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31808495430619055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5256167545173369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.474773013350632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.707096213962642, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40207033056132035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05752166917862722, enabled: true}
  - id: 1662
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0752864725037747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9110531210798687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.678697882353184, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5638016664468262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2434488226616764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1985343532124328, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1663
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21175734223384923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.727065983930002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8001687594283484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9748718671514207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7013264070644425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5455252601623644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9280884532655973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7907050124440365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3927004432253163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05179745958734222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1664
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9266578782129264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0860973851559872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.764179396335589, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.865654803093176, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30134643126634864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1665
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7629271628183392, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8727213100165002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5352285483513843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.573130568399188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6638836948091673, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8656206850767778, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8114410790948796, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9863392437936538, enabled: true}
  - id: 1666
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3467504491758414, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2093842724885275, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2494576222450373, enabled: true}
  - id: 1667
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07330021414033405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.138251169227696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1668
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.616279576523226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8270697222144465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38616312543681397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.119685442345573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.253649964908223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3414541570115848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.818739077089085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1669
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8593782334912703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5636110442525792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8380841970038155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7415470001433369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7063247093821876, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1695673350408764, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.019641210063430226, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1670
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7348648295089935, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44201398325405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.162862001712892, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1671
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8943404978691952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8645147439600275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4276283278980235, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1672
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5261072037278132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7024961461063761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0968559762246888, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20920970397480443, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2193440104129426, enabled: true}
  - id: 1673
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1107442256940125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5751048392803708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3728536302376401, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0480744226043157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.902310078695016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0157211601875784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2636037904471464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5624317891809416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3088863392915064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1674
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.320025343864516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1022974645673473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8733487005160163, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9780078341200391, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08766206967514723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7830329992255698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5919935297055388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1675
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14604493790854772, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4862827682898659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6911917649310058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7040186371465857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4507910726221858, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4426373435591628, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1676
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0914468470649994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5134070439477461, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6304064796397226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8442382390813248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2847990196778665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2770493006008563, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1677
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.659138928178969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8839383835202963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0985293906491989, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9113325053429512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5675764784950372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.084992219526779, enabled: true}
  - id: 1678
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.306599169908651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2832567944660486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1980848390425283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.551030283306383, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.856888333784365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3297778015386049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2653972643445025, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8150832990365311, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1679
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32272652757404946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4930400920641222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4337246756422013, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.949580220364728, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1680
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0099791939680967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0658885105654703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0989581206389367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2930282633129996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1030187879852345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6377370886868505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21707710782894826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47820320784527937, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1681
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2428135408394163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9983135070369773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.745802590485795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9137376812795628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8122769953729484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.04594596731192835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1682
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7266617600765595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1973677840744132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21706008226174411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0851429295609818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1683
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.778061447643613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3397376340499225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2482478528934648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30082093330539805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3580565654875991, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1583018423948517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1684
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16448215014412493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3455405008253505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5073519372990808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6066391633337365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2128598591409294, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1685
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0338904976218246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9191837805453766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4801500397147824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9988235194806385, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0813272663058593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9699422401476154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3634261221637787, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9468068524915616, enabled: true}
  - id: 1686
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.587348146813233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8654541209453654, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1506546115003142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17966712787571493, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5966473117886547, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1687
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3101900287487203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5629650400901403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8811128848454703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4009059178513129, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9039840805175025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9521134095163098, enabled: true}
  - id: 1688
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9307025376162481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.777562187463775, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0066883357245326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1689
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.037498352917571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7876139359155405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4311206592878134, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6027583510827765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1690
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8675144741777405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2593524648164818, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6005235861678235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06974929823025455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.835169372914096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1691
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6687582504102346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5077034560516414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3801963029705933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1591766314872496, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2750018653715558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7804059507869017, enabled: true}
  - id: 1692
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39653745151624437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8188700817832364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5148854209211229, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.470142604542502, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7471511851996901, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5474301083223831, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9148729815599075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1693
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9685134864785727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44792398981376474, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9225103910390295, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9587034928190183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8458391475629707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.047631180922843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1694
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.879089868328264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9143272484350518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4371547610976083, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14787108682531963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5244059977343642, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1695
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10832012558169588, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07372237867245013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3567553258809752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8743400923441226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6343231507754498, enabled: true}
  - id: 1696
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.016581172580654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2425634103195073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46842970536459066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.013945843221015, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1795738779108365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.057277097275754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1697
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11852719538908181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.985874141389669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9761690660222917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3367796668882498, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6840894160521855, enabled: true}
  - id: 1698
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9858958946977334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26480186751892343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9446967990679926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0098322633300403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4057676538558468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8410936797659925, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5587144736353091, enabled: true}
  - id: 1699
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9862858332886826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0377263161119352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7891468406226712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0471935113376063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4373964323861552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4487234300820011, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 11
    created: 0
    members: [1600, 1601, 1605]
    representative:
      id: 1588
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
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2357201774795865, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.5644631373097133, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7725773358111192, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3815542054406835, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.3132212181327967, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.1163002610897036, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8233438634951118, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5761683078768922, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.11878328890437417, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9560213361842195, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4757761886482005, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9760331302814751, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.5497861633776364, enabled: true}
  - id: 13
    best_fitness: 6.065853825256406
    last_improved: 14
    created: 9
    members: [1607, 1608, 1609, 1610, 1611, 1612, 1623, 1624, 1627, 1634, 1637]
    representative:
      id: 1543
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
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6365306500854759, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4926209237766148, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.015936934370588185, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9419278931181119, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3216616608225775, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8658268535287137, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.011039982444057905, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.30193698130385, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.4827717374271994, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5924677266158138, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2757381143676275, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.47384681615927365, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6061777513779467, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0083168001292089, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2623411764256198, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4388033398925134, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.039536997587406364, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.0989296401006197, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.3544669894087371, enabled: true}
  - id: 24
    best_fitness: 6.065853825256406
    last_improved: 15
    created: 13
    members: [1614, 1615, 1617, 1619, 1620, 1621, 1622, 1625, 1626, 1628, 1629, 1630, 1631, 1633, 1635, 1636, 1638, 1639, 1658, 1668, 1695]
    representative:
      id: 1550
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.459283403263867, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2014844858494427, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.984811177431209, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.21319051191136407, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.44518929800289664, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8975965618862711, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4019944025903914, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.13539099545505218, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.3132212181327967, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.26247455458942315, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3042449918639249, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0527143554651621, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.33840578601485427, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8381451826832502, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.026962326691292227, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.0647944516498993, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9122193602770382, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.2455550706594019, enabled: true}
  - id: 27
    best_fitness: 3.0283555133414097
    last_improved: 15
    created: 15
    members: [1613, 1616, 1618, 1632, 1640, 1641, 1642, 1643, 1644, 1645, 1646, 1647, 1648, 1649, 1650, 1651, 1652, 1653, 1654, 1655, 1656, 1657, 1659, 1660, 1661, 1662, 1663, 1664, 1665, 1666, 1667, 1669, 1670, 1671, 1672, 1673, 1674, 1675, 1676, 1677, 1678, 1679, 1680, 1681, 1682, 1683, 1684, 1685, 1686, 1687, 1688, 1689, 1690, 1691, 1692, 1693, 1694, 1696, 1697, 1698, 1699]
    representative:
      id: 1546
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 28
    best_fitness: 0
    last_improved: 16
    created: 16
    members: [1602]
    representative:
      id: 1602
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.510932596888609, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.030483499026271454, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.018018889729689458, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.638820695951907, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.05815339434188904, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9245174173835258, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.814191748902295, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9796019601322369, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8757326614458656, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.082306510373092, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.526882863174158, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.1302758584209011, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.008839127589752804, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.805965468735177, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.2659186660686761, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.2062051576335207, enabled: true}
  - id: 29
    best_fitness: 0
    last_improved: 16
    created: 16
    members: [1603, 1606]
    representative:
      id: 1603
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5958239463602909, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2357201774795865, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2828643594497322, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.5644631373097133, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.13734152012605919, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5967189949378211, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7773092484820068, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7919406889022713, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5195533457906054, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8247610868941768, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6010345841617453, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4120494395648867, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.2453926173217979, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.011468012004644978, enabled: true}
  - id: 30
    best_fitness: 0
    last_improved: 16
    created: 16
    members: [1604]
    representative:
      id: 1604
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
champion:
  fitness: 10
  generation: 11
  genome:
    id: 1131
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
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
history:
  - [0, 0.996850722406957, 0.010061335194037332, 0.0991793282110583, 0, 68, 4, 6, 20, 0]
  - [1, 1.8294266266746098, 0.04322702659400829, 0.22661483062142143, 0, 190, 6, 6, 20, 0]
  - [2, 1.8294266266746098, 0.0371111718654863, 0.20118783112090322, 0, 200, 7, 6, 20, 0]
  - [3, 4.0558342455350385, 0.11530722404474775, 0.4910573658266737, 0, 345, 5, 6, 20, 0]
  - [4, 4.0558342455350385, 0.1306830205556791, 0.5444263399153102, 0, 400, 2, 6, 20, 0]
  - [5, 4.0558342455350385, 0.18645643192173034, 0.6983358598836676, 0, 500, 1, 6, 20, 0]
  - [6, 4.0558342455350385, 0.15733402962210244, 0.5730618123495654, 0, 600, 1, 6, 20, 0]
  - [7, 6.6680553132926415, 0.2821738966534279, 1.0487317239555516, 0, 777, 3, 6, 20, 0]
  - [8, 6.6680553132926415, 0.34523587153249935, 1.1064858597080438, 0, 800, 5, 6, 20, 0]
  - [9, 6.6680553132926415, 0.24400646225245354, 0.8857376804833382, 0, 900, 6, 6, 20, 0]
  - [10, 9.170720959545596, 0.4045776692745184, 1.342261714607672, 0, 1093, 12, 6, 20, 0]
  - [11, 10, 0.7684935253306533, 1.9543962664204018, 0, 1131, 7, 6, 20, 0]
  - [12, 10, 1.3607587320238226, 2.480550178894415, 0, 1200, 2, 6, 20, 0]
  - [13, 10, 1.2458788458332903, 2.475145461088435, 0, 1300, 3, 6, 20, 0]
  - [14, 10, 0.6141857918686856, 1.7390413645643, 0, 1400, 5, 6, 20, 0]
  - [15, 10, 0.43740683566661254, 1.3694218608068545, 0, 1500, 4, 6, 20, 0]
# checksum fnv1a64 64e933dfc13b167d
