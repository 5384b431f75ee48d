taugait_checkpoint: 1
generation: 40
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

rng: 8486232071192231393 3651876507724011437 16178859587195566043 10335388169457574827 14811962828364823868 3945763627865986535 11852711226655790701 14429085648679592430 16858933708175721047 5253822420249016257 76014024465305612 3033250853872278958 12798865908817812111 11283575808872431842 10504927227987648905 13312969015228365573 16975357563618004175 8774077052685911308 3876027828326444128 8493351434799751136 5994079691514089782 14916049909202626904 13604878269345268903 10099052636193722647 13985339846070044325 6636585577607018007 11867720349368343551 8128363909056171455 10383470098478502130 7011017574230834737 5481736924011881003 13029028773497277172 12931486862573487132 4306133334178982072 6705380702988754406 17912335932496964983 3925859727628590011 14020732497929353345 7421570445652633377 3006681116523016481 4284580045350443650 17140546795972038300 4276084507255136368 8885543748146525951 4566613645728494636 11717680714513791927 10019056356376332210 15782411946327686616 2871895760689295006 15104317866641339364 622262271611505606 15782934357876792045 773470247792897632 16321381904954333028 9316064366027102451 6469173786941054767 13853909012557220863 15591476413494385876 7394845372852577008 111235365174712268 16623149078321344551 1519158456050189419 17887929433451120785 10212540060171499009 2245912065790226893 9224530015900730531 7322016395429231427 17846212510582763332 504248020791829320 9383322026636150965 9157793076603515414 10410470135004456875 1616725038171906830 9951268498735113721 5513990211489361873 5970865658244737819 441195793760682322 10248605826783506590 680497387215794071 5730563946964493038 13038924110831224969 2758238827386689900 17284844686278297993 17522060457150650096 16481777511951330400 15800594152502835468 16655615226959659616 3197813196245794587 5341385389400573184 8851779462485643997 2500368848217931930 319797174319190080 2833454981355616715 13818217939377395824 6583336653155043825 4956229263367493054 2441885945188043434 848565962709969493 18067322224418810869 7650904878960743845 17851897569961145386 5009338337499959030 3979004176616769093 1407592675736274773 17255567576719004109 7151685293831165474 2405432284100839093 3565060723941512280 16040388108816492385 13255748706675841751 5960771039668631687 12832256528917514147 14745323760567473662 10279206657830884693 9953878473484307330 12153442505892182064 4196242210304020048 13036061748150447384 7005763579135969429 5271223543237672520 9729320290688845883 6357593476110218830 3579327244459028416 977235280293976903 13862637921603081822 2365867596077483268 13839276841604248782 8637496093366968990 12992791931951807050 4295112906949697081 11968756001193816030 16446965005511618915 6739631269018307654 10164572308620693327 12260104503752150589 6760090956931546403 17334783048690316684 16786819557148462928 17658588211663839106 11272743862361803928 16757241185932935657 16295253045784173002 16002877021934078882 3061513122075209531 5278397762538996909 2944268377347889923 1426622537040345707 5609983840680553237 17491584701188024346 6602671329390793404 3196939304014915605 11337545856818587546 5934525442703011961 3961426067067702420 15674440767976930678 16580113052251618742 11176355667825569661 12092754098373601673 9400949423234407496 17145222666403532745 7955778714078945130 17091326861949598672 5771621993414033680 6870716676071562912 1560532637226384877 9603206959707533920 3280791964915970100 17963366355651598333 15620877829859170888 12991483959135604291 10866766863366270767 11240945320387174188 6113867004344118724 16618081951046240548 16839241541446730597 1980845179223490912 17921348055888055727 15632453654528575600 16195961468001504693 1678310782163023624 6769552796085403106 3389146218266283788 16874779058362395936 7426953125744104675 11151139289503839011 5798720854453945790 10145052600576056775 5098454152377133448 5273872884656924295 15325849396158417258 12600304964064503319 5193429024359699777 5914549630467694839 5150399614026047660 13993694670490517864 10189704874985968310 16184332366670897574 19406011853494927 8718383093882434619 12187665640025839468 3605000726680390416 4471026185518584764 1573186912022119978 8840125769575325942 2035836096773794851 9947088108371482053 8748709842260165534 1924559208425882237 18431146893506478949 9832847330510781448 13788466139020576978 18091955954958527368 15903336535522252380 509801916184103328 10476617398537411552 14206294962514861483 4668585916354126387 14011625346489842242 6047239354063104199 1493253524812474772 2976026034313595824 18023453265396980168 8639328994873984751 10550869842074697803 6148917233010609895 13703324564721996377 746601348831856226 5189715169225266971 4894767102561570415 1221312725949656556 7040910968783964252 4698293089322742787 1587405756841438292 7781584146463416850 4719233993408753731 12969602657334879101 12448251904021833740 2463478251602228120 8539803906498788520 17440735939073200658 16295000698495734127 5439532558284416373 4200254380240249368 12075473136815057362 7275823301376488280 14512114659129885402 12085066770630001168 7714167635397825353 5279041877055683131 14091911569354288158 14768518407799096467 624463255054508601 11297266381776620778 9909171057807822378 305371597380287762 9932932857216055068 4441006192307485167 3153434671402531018 9737500442359369978 15457164255524980309 836632211213608610 18240004852965979719 7718401565357928085 724764624511734043 12445775470505484578 4912000774993368000 4528306861034585852 13481367954104006431 11978075482937635037 14204708026485427739 14916361854661387838 7748532480388735236 12663461400051692223 3111189573933832031 17389089701615286764 13226096610149293850 520438432237710987 2983625933301998489 18170067855073438690 16348200425591327668 12483270301852917516 11393505517601380463 11842536410545685759 2486134419902402246 9395742956335991713 8911655934906734812 17567887913207101511 10387842036934444680 10757869123783945338 1744467112662811757 15126555280862950019 18200682342108199584 14530239607305153627 18251237481662324213 1154673701679305825 5702036111421106893 7673614377091753402 10646971856717224554 16014546121170570081 6796048941199693361 14923111182592634915 6982690996289267091 3057955435663434106 3517122044270946237 4110507297229294501 17117186354957065706 3198255937849558700 17570736878992460567 13966669611955116522 14597805445827965319 2562824011292336163 5210499193790544559 212
next_genome_id: 4100
next_species_id: 8
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 8, 12], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 11, 18], [3, 5, 3], [3, 6, 8], [3, 7, 10], [4, 5, 4], [4, 6, 9], [7, 6, 11], [8, 6, 13], [9, 6, 15], [10, 5, 17], [11, 5, 19]]
  splits: [[0, 6, 9], [1, 5, 10], [1, 6, 8], [2, 5, 11], [3, 6, 7]]
genomes:
  - id: 4000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 4001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4687348666365563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2629052708596059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5923869515291713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159662953819645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3011695608499334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.876211847942214, enabled: true}
  - id: 4002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.495444522094218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5130391829519136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9378670418318903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32759853907803504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9133054238682194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.108068783169845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25922397270914344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7756294573563551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3410324193628476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04532434198870358, enabled: true}
  - id: 4003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5130391829519136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.232544683048998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8743494358993577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6042181374251223, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3955099370233603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.270452016078779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3410324193628476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0106481702375594, enabled: true}
  - id: 4004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8395389350925315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7371700490386123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.04156996030069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1385338171030766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3608396498217248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9705676991734822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3410324193628476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23794091905340975, enabled: true}
  - id: 4005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.756262316548022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6079386164559705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.07408840889311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159662953819645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.536068530854328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0068567159563584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2431547916513268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2971974518303773, enabled: true}
  - id: 4006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4687348666365563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.136899786453169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6952356032191324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0081434541976817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.650093561162798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.270452016078779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6943364242917427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8093201327070096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1828011888706724, enabled: true}
  - id: 4007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4697306237590366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.04156996030069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.420464354542443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3608396498217248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9705676991734822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7114327465500998, enabled: true}
  - id: 4008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7471881610072331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.04156996030069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.420464354542443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3274513481564306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2132090317710267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0451611385725967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4472580069581791, enabled: true}
  - id: 4009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.214485438639312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5130391829519136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.937877115858001, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32759853907803504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9133054238682194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.422374440523106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8815199182677775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3410324193628476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0106481702375594, enabled: true}
  - id: 4010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0345321897974706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.060061420827567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6952356032191324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0081434541976817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.650093561162798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3955099370233603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.270452016078779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8427578538780028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 4011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.049022446366714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.293664859990479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5602360659310579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9831011655525337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.146043310545402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7424646790528748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5914113532910161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.316350737720093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.487490945798229, enabled: true}
  - id: 4012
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8946006155611135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4727189600210284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6972683524896564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4982859540681237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5287222621005028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1197395847860279, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5830140941187801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 4013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4982859540681237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9549507878276422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 4014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7275266286268356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5130391829519136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2757755253768304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32759853907803504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7681349600172986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.363683217734663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3325796615406888, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7380371682785325, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2496582759867676, enabled: true}
  - id: 4015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1333187058202823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49444188799119876, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1844779573839324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8624845154816917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2461959295626803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.057058568686635946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6583136861421572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.732653987599325, enabled: true}
  - id: 4016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3315657734111195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7337860499690086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9831011655525337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.667225588688559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6184617102958495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5239818097701349, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 4017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32794640435414646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.015066372471583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.489435315764796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36934874651298105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5914113532910161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46583770056963336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3450276541254593, enabled: true}
  - id: 4018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6042181374251223, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2080550011325992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3608396498217248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 4019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.270414236736791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5923869515291713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.739414017852033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0068567159563584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.797155349431705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 4020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8667052558867443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.022384954209805574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2957422072672822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8570441737067416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9855837094806865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4160091456743829, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.316350737720093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.154285300697065, enabled: true}
  - id: 4021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.028174111094716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159662953819645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7379691728410012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4472580069581791, enabled: true}
  - id: 4022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1208818927783954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.022384954209805574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.015066372471583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022673545925901983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7918339382850001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5914113532910161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8093201327070096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.154285300697065, enabled: true}
  - id: 4023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3679280335193296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5130391829519136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9154648068022575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3297745739377467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9133054238682194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3823134492110842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8185055301407276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9682813519639866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7271405346543809, enabled: true}
  - id: 4024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7160386932924909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0630953492015267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4881613832680224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18786261609132304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6639029154789422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 4025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.571731825944279, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9100548118772964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3220098200712462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6445244328782627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10660695284879518, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.672981962196382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3676052159086539, enabled: true}
  - id: 4026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24636724639769292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159662953819645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8093201327070096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3391141093351908, enabled: true}
  - id: 4027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4687348666365563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4329817373731806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4982859540681237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7263532250994684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1814326335903096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5287222621005028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3983054134979298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0441981862778684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 4028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9588263690626477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.288452079536868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9378670418318903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.915081081041863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9508364011010046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5094201759248471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3818598630715797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0502456879651414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04532434198870358, enabled: true}
  - id: 4029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4782354162882663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3361935322179104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3768417735358978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.536068530854328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22504349936828272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 4030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48326928106584993, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.04156996030069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3877093097993853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3608396498217248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9705676991734822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4472580069581791, enabled: true}
  - id: 4031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239174954783512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9676553943172856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07744055402855832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6222729577798611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.899850717773587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18337053688897842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4553808226496858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1197395847860279, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5830140941187801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.236898184371849, enabled: true}
  - id: 4032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6811179377247436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45369096876790804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07751248709871811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8033955343307047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8135226831710298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9701755771493625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9585194010827945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.833899875684641, enabled: true}
  - id: 4033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.030491678043856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7829578299190378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9591339525557788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9549507878276422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6094777148836072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2764091896429615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8248231006250093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4472580069581791, enabled: true}
  - id: 4034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3315657734111195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7160386932924909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07751248709871811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.146449047422229, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9549507878276422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.36236531672866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4881613832680224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47486175671355835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7488454981383306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029135612946439, enabled: true}
  - id: 4035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2967697674960705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7160386932924909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18800242955863647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6479411964531496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9549507878276422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6359661706553807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4881613832680224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18786261609132304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48451194710908596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8980719081758486, enabled: true}
  - id: 4036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.030491678043856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4727189600210284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10252722708153583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4982859540681237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5287222621005028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9077756294446586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5830140941187801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 4037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4687348666365563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.022384954209805574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.015395924464471133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9577218537300682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9794652606613398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5914113532910161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5885807339437117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4401848082778201, enabled: true}
  - id: 4038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2629052708596059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18967822411494129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159662953819645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3608396498217248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4472580069581791, enabled: true}
  - id: 4039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0874561722889378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4536018671681998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.536068530854328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06486076622450276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7745022966074927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3423730435227346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4821765757239989, enabled: true}
  - id: 4040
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
      - {innovation: 0, source: 0, target: 5, weight: -2.4156834082609486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0414082575132753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4728848557552676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.536068530854328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7347141132514674, enabled: true}
  - id: 4041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.15653204946831, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.023879476370363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5584456404497344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25922397270914344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5676052797474456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5830140941187801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 4042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4687348666365563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7027927954321439, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.015066372471583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.518899606342776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159662953819645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3387943403908984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1277421844130697, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6574828866304234, enabled: true}
  - id: 4043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4687348666365563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.022384954209805574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.357902857397967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6550520603435679, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2259415053442715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3608396498217248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8492320853726969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.316350737720093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.154285300697065, enabled: true}
  - id: 4044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.030491678043856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7829578299190378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42708206573650065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4982859540681237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9549507878276422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4881613832680224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9687591206319722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5293137489587754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5258520295500522, enabled: true}
  - id: 4045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.0757471273399215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.022384954209805574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.015066372471583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6553723091904131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.06217743347651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.782193133046023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.316350737720093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.154285300697065, enabled: true}
  - id: 4046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.032348446480602644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9040508493288439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5076882148748205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.40129245559618676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32339589499975246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8251439151565387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3325796615406888, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17165015082135293, enabled: true}
  - id: 4047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33028220877366943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.04156996030069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.420464354542443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3608396498217248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9705676991734822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8110082068770761, enabled: true}
  - id: 4048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3315657734111195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45369096876790804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4982859540681237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9549507878276422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8022105248775409, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6038232616166703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6844068492859146, enabled: true}
  - id: 4049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.030491678043856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4727189600210284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.703285006822526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5830140941187801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 4050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.443295309167397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.536068530854328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09450658295527936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5559850410698349, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2496582759867676, enabled: true}
  - id: 4051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.049022446366714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6256626140892452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5602360659310579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.620346226674593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7424646790528748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3325796615406888, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.316350737720093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.154285300697065, enabled: true}
  - id: 4052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6959273636743801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5923869515291713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159662953819645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.136979504428259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8458653229797388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3240327756813377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1386539096621466, enabled: true}
  - id: 4053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4687348666365563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.022384954209805574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.31720828865781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8986849390964899, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8248231006250093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8476995881840488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1758779936522123, enabled: true}
  - id: 4054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9622008767082096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.856232282715447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6822327102261319, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159662953819645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16968146932455053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8093201327070096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41658225862647646, enabled: true}
  - id: 4055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4687348666365563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.014682181079021361, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5923869515291713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0491147628734847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3983054134979298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2971974518303773, enabled: true}
  - id: 4056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4687348666365563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9378670418318903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9577218537300682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9508364011010046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.681440791473916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25922397270914344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3983054134979298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 4057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9845433627887785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8237031717632428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6036794040519378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6445244328782627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.241387306081191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46262709961013054, enabled: true}
  - id: 4058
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
      - {innovation: 0, source: 0, target: 5, weight: -2.443295309167397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0337213771451124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1987576556173534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8624845154816917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03651124292537955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6758837108124292, enabled: true}
  - id: 4059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7906942327126204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9577218537300682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0591518177223356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3983054134979298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3410324193628476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0106481702375594, enabled: true}
  - id: 4060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1454373405537868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.015066372471583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2316006190791176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5865094272201623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8734232706977256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4986080231836165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02952641935506073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.316350737720093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5197266432850997, enabled: true}
  - id: 4061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.049022446366714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0010955572051117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.767136024257487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9831011655525337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.868345681670704, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8624845154816917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5914113532910161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0354822688813354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.154285300697065, enabled: true}
  - id: 4062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.801669107479149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4885047636497915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9378670418318903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6045223470576517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.575237371995437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.050375824972719085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7756294573563551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04532434198870358, enabled: true}
  - id: 4063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.443295309167397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6743189174212503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.772913035611647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1537533536622828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 4064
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
      - {innovation: 0, source: 0, target: 5, weight: -3.1473031103925853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4727189600210284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4014852820358318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4982859540681237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9378032384699935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5287222621005028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1197395847860279, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5830140941187801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 4065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9449528282434447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45369096876790804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07751248709871811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7697680757695213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.716533764464844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3618727592082443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0996789749684197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7917619960046927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029135612946439, enabled: true}
  - id: 4066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7643784593656039, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.015066372471583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1270550529899777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.244917831185672, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6583136861421572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 4067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5130391829519136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7371700490386123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6550520603435679, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6042181374251223, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.426275362970007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3608396498217248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0342511051031638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2431547916513268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.081388893181147, enabled: true}
  - id: 4068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.577815124478527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7371700490386123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5666574834295748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6042181374251223, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.013319865200240866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.472534580348114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8093201327070096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 4069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.920268769170335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.743433310681845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4839821341277221, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0479955083226744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.611587220820474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9018158166044201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.316350737720093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.154285300697065, enabled: true}
  - id: 4070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4687348666365563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9378670418318903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5923869515291713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159662953819645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5578311388018258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25922397270914344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2971974518303773, enabled: true}
  - id: 4071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3315657734111195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4443885072979098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07751248709871811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4982859540681237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.716533764464844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4881613832680224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45117579415813874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1865346267033572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 4072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7829578299190378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5629641798558588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4982859540681237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8624845154816917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5001007382997678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8248231006250093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3893076740198773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.545629855773066, enabled: true}
  - id: 4073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9845433627887785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9100548118772964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9831011655525337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6445244328782627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5914113532910161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.316350737720093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.154285300697065, enabled: true}
  - id: 4074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6646584936222746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.767136024257487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7368669343586105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8624845154816917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5287222621005028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6583136861421572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9271040678784703, enabled: true}
  - id: 4075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4982859540681237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9549507878276422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4881613832680224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 4076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3315657734111195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9225394901977224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3614820107951384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9831011655525337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9133054238682194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7408374257838415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7612853403516546, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3410324193628476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029135612946439, enabled: true}
  - id: 4077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.60694572120203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7829578299190378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.015066372471583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5021017784097408, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4320523373408862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3983054134979298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3893076740198773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0794038464476277, enabled: true}
  - id: 4078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.330299712359536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7829578299190378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4982859540681237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9549507878276422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7123617138312963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4881613832680224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8248231006250093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3893076740198773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 4079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5130391829519136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23316727596403075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9261425255795714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6042181374251223, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1385338171030766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3608396498217248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8815199182677775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8868424057608095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0106481702375594, enabled: true}
  - id: 4080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.141184835835778, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08983820446718271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9392867486667758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9508364011010046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7793971044801657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25922397270914344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18786261609132304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2431547916513268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0969880748929495, enabled: true}
  - id: 4081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.987089722086952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2629052708596059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6933702726507711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159662953819645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0068567159563584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4096976921031323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2971974518303773, enabled: true}
  - id: 4082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.642888663391985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2312639974151405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.972920159680941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8677021662755828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8984960616825477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4066078080593143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.715588162189825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 4083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3679280335193296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5130391829519136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9154648068022575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6868418102479771, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9133054238682194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6605165619933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1731581688056898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3410324193628476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7271405346543809, enabled: true}
  - id: 4084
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
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6528941116791025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9149299168230646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5287222621005028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3893076740198773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.645667996587327, enabled: true}
  - id: 4085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8389977817139116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.420464354542443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4890760702588122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4472580069581791, enabled: true}
  - id: 4086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3315657734111195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0445476570087258, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6952356032191324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0081434541976817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7623091766244516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3955099370233603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7917619960046927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.427160158659583, enabled: true}
  - id: 4087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0345321897974706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.136899786453169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18390386792981062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0081434541976817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.650093561162798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3955099370233603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.092947928662166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.851020284881313, enabled: true}
  - id: 4088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7044789257370825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31093342347968717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9428619447690301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724780504995557, enabled: true}
  - id: 4089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.767136024257487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5727457683335849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159662953819645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7055014249619176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3133946412750578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.307238531668132, enabled: true}
  - id: 4090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4687348666365563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2629052708596059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5923869515291713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159662953819645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2073479397809399, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2971974518303773, enabled: true}
  - id: 4091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.058124300118224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043924544544747146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07751248709871811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0081434541976817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1859602456873555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.716533764464844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.270452016078779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3590208064650148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7203084797806318, enabled: true}
  - id: 4092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9313823966725994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9100548118772964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7089217417646954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6445244328782627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4522556811852874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1935889355672344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9904490321412183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 4093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4687348666365563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2629052708596059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7036418220190328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.164902966895062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0068567159563584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2971974518303773, enabled: true}
  - id: 4094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.552676145111653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7345147953171582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.004281250042345253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6445244328782627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.30095083312206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6622417533050503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.672981962196382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3676052159086539, enabled: true}
  - id: 4095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.443295309167397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28778329538282765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.536068530854328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.649325676527298, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2375237104435722, enabled: true}
  - id: 4096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.030491678043856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5130391829519136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9154648068022575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4982859540681237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9549507878276422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3823134492110842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4881613832680224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0839888470270325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3893076740198773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 4097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6362176019258703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7301517255970587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07751248709871811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6878929769578882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6340119877112462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3325796615406888, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029135612946439, enabled: true}
  - id: 4098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5957391743501019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31598739113482877, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3325796615406888, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1304901490122788, enabled: true}
  - id: 4099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9100548118772964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4210829897439394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6502703528496099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.382354829983544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6233991144865855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.619386839680604, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3676052159086539, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 9
    created: 0
    members: [4000, 4001, 4002, 4003, 4004, 4005, 4006, 4007, 4008, 4009, 4010, 4011, 4012, 4013, 4014, 4015, 4016, 4017, 4018, 4019, 4020, 4021, 4022, 4023, 4024, 4025, 4026, 4027, 4028, 4029, 4030, 4031, 4032, 4033, 4034, 4035, 4036, 4037, 4038, 4039, 4040, 4041, 4042, 4043, 4044, 4045, 4046, 4047, 4048, 4049, 4050, 4051, 4052, 4053, 4054, 4055, 4056, 4057, 4058, 4059, 4060, 4061, 4062, 4063, 4064, 4065, 4066, 4067, 4068, 4069, 4070, 4071, 4072, 4073, 4074, 4075, 4076, 4077, 4078, 4079, 4080, 4081, 4082, 4083, 4084, 4085, 4086, 4087, 4088, 4089, 4090, 4091, 4092, 4093, 4094, 4095, 4096, 4097, 4098, 4099]
    representative:
      id: 3968
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.6330523185618127, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.08983820446718271, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.1257609524053718, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.8851301044294737, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.536068530854328, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.5287222621005028, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.18786261609132304, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.916855587030456, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.31827296181086884, enabled: true}
champion:
  fitness: 10
  generation: 9
  genome:
    id: 982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
history:
  - [0, 0.33193518169248, 0.004066489783467193, 0.033734715142171565, 0, 51, 1, 6, 10, 0]
  - [1, 1.2148291877122939, 0.01909843489588085, 0.1294860252959659, 0, 121, 1, 6, 10, 0]
  - [2, 1.2148291877122939, 0.012317045797158253, 0.12086306242636435, 0, 200, 1, 6, 10.01, 0.01]
  - [3, 6.331032400022574, 0.07777929238098129, 0.6401498656408949, 0, 374, 1, 6, 10, 0]
  - [4, 6.331032400022574, 0.08343737561870938, 0.655219487343195, 0, 400, 1, 6, 10, 0]
  - [5, 6.331032400022574, 0.11706375295957526, 0.7271837439279225, 0, 500, 1, 6, 10, 0]
  - [6, 6.331032400022574, 0.0640302592898661, 0.6298716721928707, 0, 600, 1, 6, 10, 0]
  - [7, 6.331032400022574, 0.1527942572220919, 0.8240972981525547, 0, 700, 2, 6, 10, 0]
  - [8, 6.331032400022574, 0.1363634614121109, 0.807421106458811, 0, 800, 1, 6, 10, 0]
  - [9, 10, 0.17594115559448775, 1.175996694286813, 0, 982, 1, 6, 10, 0]
  - [10, 10, 0.1211540269235218, 0.9980068415614434, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 0.24206344055241108, 1.3188797736691438, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 0.3442613057236926, 1.4099404123659953, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 0.31194738284338824, 1.2908508564761794, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 0.36436054690347547, 1.340435901055353, 0, 1400, 1, 6, 10.01, 0.01]
  - [15, 10, 0.5602702261152254, 1.7993212036191217, 0, 1500, 2, 6, 10, 0]
  - [16, 10, 0.44861746079644144, 1.514678936431998, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 0.32912771148922926, 1.1847523217035114, 0, 1700, 1, 6, 10.01, 0.01]
  - [18, 10, 0.42598378155247796, 1.4677889458124138, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.46380076248142743, 1.5056938746683894, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 0.6090390193561032, 1.927644057865461, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 0.6307744770164014, 1.8822524502267175, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.45539073633480315, 1.6925536069046814, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 0.5488766038469928, 1.591235279671692, 0, 2300, 1, 6, 10.01, 0.01]
  - [24, 10, 0.5006641162106154, 1.5457241096856822, 0, 2400, 2, 6, 10, 0]
  - [25, 10, 0.48742849308249553, 1.6723149729263018, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.5626906591221889, 2.0399613885411814, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 0.469904636213591, 1.6110934661480163, 0, 2700, 2, 6, 10.01, 0.01]
  - [28, 10, 0.30452668485525475, 1.1369192340010696, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 0.2052072286913945, 1.0778207433362712, 0, 2900, 2, 6, 10, 0]
  - [30, 10, 0.3592553075154026, 1.5384341402005586, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 0.31525071212329836, 1.1978347562147051, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.5977362417843242, 1.7196097627810678, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.58229044198141, 1.5212073028393003, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 0.5762772687607419, 1.5326416855793632, 0, 3400, 2, 6, 10, 0]
  - [35, 10, 0.3831544001919908, 1.3060625315344025, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 0.5750065318939706, 1.8882858464541736, 0, 3600, 1, 6, 10.01, 0.01]
  - [37, 10, 0.46868587864884176, 1.3370303417333835, 0, 3700, 1, 6, 10.09, 0.07]
  - [38, 10, 0.7181234885445739, 1.8616240226758862, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 0.5033505105795784, 1.7450896814516055, 0, 3900, 1, 6, 10, 0]
# checksum fnv1a64 2672dc27c3c3438b
