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
  target_species: 5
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

rng: 17235537820980830722 12730624917246875104 14194125254646469110 2280220485915957744 1589403908332958526 623624814430478629 16097361342066927658 5851664058472416610 7937492159228360841 12713508439185881308 15032779978665273517 18021885223479135631 6083700412382102974 4359704337277861728 6664545176435561033 2734103883119521348 9194338148037411823 1658366983912316382 662785576093920526 5337422479998048349 7906247281863495237 13935937318379232220 3703287265462257584 6297671248273742953 1190781914052009418 592529429441167475 2315219140442000815 9705349133783950431 5827537656565256190 13956906139943314689 15546080225431557395 9735023470442577685 10119256836573846228 18370271814920642538 14312368416989063148 8948596198803133576 13756089136456934636 16680345063533723672 9219530596833550113 12121649648088387833 836422392463604892 7278901951650679314 237604356701169286 3674521232381933299 10491800906126126084 751016149725965868 12277261047377495610 12239121748198002956 13542613734331869062 4323432623222132237 2055733770813632712 11834538964740730837 12445563256687490619 11272324149966592045 15327291745823823080 6090338404342977140 14610562576655540531 11133939655124975458 10907066061482407573 3954501109562796911 17017177789015893418 12875869835812844227 13038906761507561895 12006176967623102824 18420260894579680304 268298196445704273 12565592502602302321 5871614440594073846 17800663297609651170 9658127119601423293 11513861366655928828 10710116459953039763 2290205404025719311 7912468297007960276 15463447745023300705 3545940471659424432 2985830952291718830 3087888955157049311 14406817396300088657 3445253101700630338 16320445876550299606 10014988537442304141 14772588457110071567 5972741464059620001 9844321414323391127 11319977674120542251 11947457213520698516 1209870394850812101 6998761600315639266 8304762375279499150 16313621241310554958 1365290872289058336 2332478632816757371 12306444504414595921 10042726258239297328 17701786406995806748 2023059154127046397 4672576575591610853 7045832530962269186 17385535413938867540 15039124908797308804 7710552356806711668 24533382601768437 8263941308020696196 2636233105425590720 9225066819381886945 8891999311552880143 16946509155506094452 10139474871177974819 17123470731374763246 4196583501968590881 13066571558250836176 15206567633995347796 14460625683215913339 9545102262629828350 3751849127228742518 6605037758696020063 10887107018922615536 1910468411201733401 9757181208207061877 7146556909969213282 1960084836299628252 10658767384744616933 7085513766451600864 1443843913758276813 18145259160393452220 1516922995750671119 11269914603611926920 8377169886245534252 9174750428535417689 10004789132051379569 4875966012331497183 7039028321446181356 9168745403241821655 16874244402181290940 5489087163997328278 3796958498149498279 12834994728267662941 4492304657324954914 13245516529043868008 279553959090243050 6105753986833599503 11008347694000145094 10713142039332772142 7065913450652631950 16971373242915818204 10477617848383113895 6232502544628271203 2551486669837424139 13632729253893622546 3735112724554499498 16041469743520539135 3340532015101757428 17779846575505088620 5415182062271079884 17542997593225386262 2676813150672775560 2789501938887674757 3675010789171647035 11795803993167120242 7782229632180877515 764279035821539885 4560074932529129516 2767969931473345773 13243368894957265488 8608538442686071056 10243207385210856619 206170770420913764 7247192191877004639 16260527272110347076 4446468951981885346 14502474049373099795 16883640483553267745 503208715071291301 3693068690851224307 5268431965479144137 9605465910383722214 15406304953147234110 18231109451884332794 14895530923330872909 10337228027513478240 8731406384524326147 6892078358161324675 490819586978755106 2175599133805948271 12254499226786389400 661879464496900557 6988302714367484432 10507185987590803515 13984402003150239044 16396536196702883922 11631101520152422156 13871032924420992961 6796597854020171058 12854721907083624616 2640908266405232864 17029872850811197131 17712065337733056066 2941821122708750220 11467785616513295426 5125685325059492547 8642903431619238505 15245889314814604123 17016306183660885143 15738764150002478325 9132543612538310806 14596486119632280559 9016036635973340010 8765176941411353995 17971580494133199354 10658316560922646749 6295032865175314443 18202249395809469118 16482487614152753585 8728542994365973633 3674847337711687905 6377277537594814469 569290767516442836 15053738571782775382 11578993737871553608 2486141367412622210 9884383686473343720 14515973714694428889 15783362369331782754 14499137396248149264 11194371638616901007 5979372478769528742 3861705846998218578 4926382684949789372 7956954797337669049 9929926511741835838 9617093252879557680 6018984007156532994 11483143367589307779 1415282175956974679 3336263692059526061 2115176781901917002 9238116109480065944 7776429507864419630 16521458947879911451 8397566485216066346 15815578866579062712 3527782580163352447 13322770991897760263 5828231795898356973 12339867615439032529 5406213140183260306 2932501356237500114 11855504743358484210 2566575974631083694 4700212171276230400 17185498901481533647 1124794792206497447 7237853068585147107 4779903021985795097 14501658842349728479 152618162631291403 9708335542521488398 4375087855933729579 10410119745117820311 6496627583928747148 3443856970346974086 10168108569458503638 976181370653520422 13407866464931785144 3613989591290488952 6472317424884779973 3668647375283813215 2554866054287761550 13837453422048692601 120369954634415204 3545729641026848758 15641887485221206021 6399688319985739748 14552589674377281792 8281235755515009579 7290605944819252562 10897852866984938617 5351670652670975910 14877000651318568054 11286549945709571923 18305965552137058605 12908265423562028356 7341901195101095038 4025828913031780390 5490903594921049942 568269127189971463 14768305135043356308 14419532123938165596 17446818265786057267 16696787561377247773 13906041585914647173 14649520111766609833 12575137725646075504 581570213171096901 1045528270432601564 13310602863762771018 15554308936068118310 5789986770472177985 3432572604084996330 17956797488733713172 12443070128625146852 7612539609534962102 15211757167835754652 3464276499414410836 14814674998015146230 12489695507358502775 10251452154773204625 9561373675978003987 8475719572745484154 4976476123314002796 11528434815692236823 310
next_genome_id: 10100
next_species_id: 115
threshold: 9.600000000000003
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 15, 32], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 14, 30], [9, 6, 21], [10, 6, 23], [11, 5, 25], [12, 6, 27], [13, 7, 29], [14, 8, 31], [15, 5, 33]]
  splits: [[1, 6, 10], [1, 7, 13], [2, 5, 15], [3, 5, 11], [3, 6, 12], [4, 6, 9], [4, 8, 14]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.820349971415751, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44330879403551565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0291296650491317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8057199596420284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3429719604841166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4100663623030527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.556076709052764, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5446996973964269, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19686833160904105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8282376294782683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4812476367498006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0091575953122986, enabled: false}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6068956970517991, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6883442042915073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44330879403551565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0291296650491317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3696930108767695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0582674463158899, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5741382951487957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9291659747192482, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5446996973964269, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7820473326503667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5330793399333844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.421706474516847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3466959537211574, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.610606047655741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.345194520978787, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5609396979649155, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9169185424069204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20192315866170474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44330879403551565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0291296650491317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8057199596420284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0499853020550174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9291659747192482, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.556076709052764, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5446996973964269, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9854809224960344, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8869576928133096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7310426294495604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0144836408038405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3466959537211574, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.610606047655741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2880105317035262, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0091575953122986, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5926262949856528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20192315866170474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44330879403551565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0291296650491317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.155815994322372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5741382951487957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7837812130967268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.556076709052764, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5446996973964269, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.074621956905223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5330793399333844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8282376294782683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3466959537211574, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2462467041587484, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3342053235370435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0091575953122986, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6711804013200902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0102066823546758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0291296650491317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3696930108767695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0582674463158899, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3429719604841166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4100663623030527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3407962348323674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0600605359459094, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5226351340684757, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8415248637415746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5231696898973164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.835503898866306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9469884582023766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4812476367498006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5609396979649155, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6711804013200902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.849947636906674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44330879403551565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0291296650491317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8057199596420284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47608675320378346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9291659747192482, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.556076709052764, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4259758224490098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7820473326503667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5330793399333844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.835503898866306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9469884582023766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4812476367498006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.380117832441708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5609396979649155, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6711804013200902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2659237286371012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5496579454370805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3696930108767695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0582674463158899, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3930335476758744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32908402535778375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6978895020743376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7868771744898737, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.775398787861337, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4024465440060983, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9469884582023766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4812476367498006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5010439669428601, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0091575953122986, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9303443808258863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20192315866170474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44330879403551565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5942907399739614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8057199596420284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8801644615101847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9291659747192482, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5185609415061025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8390675505981546, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5446996973964269, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2381100377180678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7820473326503667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5330793399333844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.45647700440949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6899437516737155, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.120731063892374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.39710772937749, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0091575953122986, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5926262949856528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.820349971415751, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44330879403551565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0291296650491317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.763742302433091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9838497370829047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6984542584428601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.998486117729691, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5446996973964269, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.824477079674228, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8282376294782683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.610606047655741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.345194520978787, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0091575953122986, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.820349971415751, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44330879403551565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0291296650491317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8057199596420284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3429719604841166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4100663623030527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.556076709052764, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5446996973964269, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9222698448427813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19686833160904105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6698440217484283, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7514890335415267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4812476367498006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0091575953122986, enabled: false}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5437890637302224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20192315866170474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2238769542484959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0291296650491317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8057199596420284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13711776140525855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9291659747192482, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.025025052395664216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2686979560021316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5446996973964269, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.485502932041373, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7820473326503667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5330793399333844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9836252438926802, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3466959537211574, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4812476367498006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.345194520978787, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0091575953122986, enabled: false}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.820349971415751, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5496579454370805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0291296650491317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.643603421806313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09764857401386227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1555681773899238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4100663623030527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6978895020743376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5973536899778509, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8984232589925336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19686833160904105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8282376294782683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6576525264060051, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4812476367498006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.08361442254754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0091575953122986, enabled: false}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5926262949856528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9692810045206928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44330879403551565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0291296650491317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8057199596420284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03821344957605677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5741382951487957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9291659747192482, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2345375455843746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5446996973964269, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9159449134027804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2547030459506887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.289342533741468, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7875402198678342, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8282376294782683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1157625213616895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.610606047655741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.345194520978787, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0091575953122986, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0322621662326612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.820349971415751, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44330879403551565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0291296650491317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4129773373788357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3429719604841166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4100663623030527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.556076709052764, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5446996973964269, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09616534920004621, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19009454443483065, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.33628818144756545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8282376294782683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4812476367498006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0091575953122986, enabled: false}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6711804013200902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.744546870527744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44330879403551565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.247538378371267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3696930108767695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5741382951487957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8736139055577494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4100663623030527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7590546114677057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3407962348323674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8380745611369012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.2934469338049763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9469884582023766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4812476367498006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5609396979649155, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6711804013200902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1700220805354125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4009516096919743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0291296650491317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8057199596420284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8809796863926438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3429719604841166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.721680905308762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.556076709052764, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3407962348323674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9190942687668759, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.835503898866306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4812476367498006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0091575953122986, enabled: false}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42876839717788245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28231929952269363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5412739747584319, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.348405280980118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5353706839541506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2896307001204911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5098759196030032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34911935678608974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.395483009258442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12293186820731841, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.761190011584848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8741644043814177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.986291969095802, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7723086348175666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8942228786740999, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29992693273223625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.9808456510771633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06490119899874436, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.748135908105086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8357593917235222, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7347219513333783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28231929952269363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.192068739121247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.348405280980118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2429616824572747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46650670630457935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5098759196030032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2989104185233515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9681764940099145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9481635023468709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.761190011584848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6613954453409631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.100985318581253, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6298081537425154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9424799165112842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5700503507764723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.170646743068387, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1970325624401323, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.748135908105086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0200839842292486, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30479866226907687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7760226412204929, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9628722551206276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3289635673631695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9788159789364979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4581660531633329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4632390736122916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3105727630977047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4100663623030527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45579220286776767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4876872067025098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06018235720817955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.57469595682351, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8452159830841268, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22322663233004378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3906690682792537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10607711617526927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.748135908105086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9449728901506158, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42876839717788245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32714165582662624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6473521683985495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.348405280980118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5353706839541506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4581660531633329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5098759196030032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7529106106990171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4779715036629497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9291721107895865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.261707002602065, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7447316774513009, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.57469595682351, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7723086348175666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8942228786740999, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3906690682792537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.872750116622864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9059324432491997, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.748135908105086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8357593917235222, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42876839717788245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6236237863623331, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.017344444234486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.348405280980118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5353706839541506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4581660531633329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5098759196030032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06533140461735643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1200004960452439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9291721107895865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.476835992153566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7447316774513009, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.394994735738756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7723086348175666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2060084248192064, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20568582835101312, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.279265323850107, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10607711617526927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.748135908105086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7631937924589003, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22448115638245997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28231929952269363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1317550091051634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7194400239040056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5353706839541506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46650670630457935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5098759196030032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5563943927297301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40146762869398356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45579220286776767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.761190011584848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6613954453409631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.100985318581253, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8452159830841268, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2060084248192064, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20568582835101312, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2224038717549544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.815334361162884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.205575022432546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9449728901506158, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19015877457329505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28231929952269363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8686271303506786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010617943164466848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43281702626045293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2896307001204911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5098759196030032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06816812570334993, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.395483009258442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12293186820731841, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.761190011584848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8741644043814177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.431150419775907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5739215487853504, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8942228786740999, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29992693273223625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.9808456510771633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06490119899874436, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.748135908105086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6863351214539093, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42876839717788245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28231929952269363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.017344444234486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.348405280980118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.235904331313403, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7595510215290192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9190123780150888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34911935678608974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.395483009258442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45579220286776767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.476835992153566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.029087794904182215, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.072222094206828, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7723086348175666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4583455965813077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20568582835101312, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2224038717549544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912130394140521, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5134040166071614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9449728901506158, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19015877457329505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28231929952269363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3845295731253549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.018963541417965857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5353706839541506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2896307001204911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9190123780150888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34911935678608974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.395483009258442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49980430723816993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8061229936793022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09986526246088623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.986291969095802, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5739215487853504, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1701180946664187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3622804920958972, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.9808456510771633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45976525116106287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.748135908105086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6863351214539093, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5829181795083849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28231929952269363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1317550091051634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.348405280980118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5353706839541506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6824557616774034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5098759196030032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1906667491336429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.395483009258442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12293186820731841, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4015399777041386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6613954453409631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.6318140404726336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9840816206895179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9196163044306659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8376417625767063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5837686507854314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4654483171854633, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.748135908105086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0200839842292486, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5341616423382676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28231929952269363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1317550091051634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.348405280980118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5353706839541506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46650670630457935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9092479919237928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34911935678608974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.395483009258442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12293186820731841, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.820860446077226, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6613954453409631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.100985318581253, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39351791315059753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9424799165112842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29992693273223625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.170646743068387, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40598949185935695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.748135908105086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0200839842292486, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0632347003192704, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28231929952269363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.017344444234486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.348405280980118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5353706839541506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39907509794442964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9190123780150888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2011452633735044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1200004960452439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7482668179373586, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.761190011584848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7447316774513009, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.986291969095802, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7723086348175666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2060084248192064, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.34006687250973117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.170646743068387, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10607711617526927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.748135908105086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9449728901506158, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154821018287211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.464086674000331, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3196954324300196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3989378643885026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5577645631867223, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2896307001204911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9508844813789825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2989104185233515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.395483009258442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10159168846672245, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.761190011584848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4576110788843772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.57469595682351, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3244702151001153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2060084248192064, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29992693273223625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2754246784607313, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31627745464416357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.96695213571459, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8357593917235222, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154821018287211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.464086674000331, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9628722551206276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.348405280980118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9788159789364979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.782300515086594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3429719604841166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7529106106990171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.395483009258442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45579220286776767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.761190011584848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4576110788843772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.57469595682351, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.504015816841171, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12831583440502226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3906690682792537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.316028464276721, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10607711617526927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.818640589796054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.122667136587346, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19015877457329505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28231929952269363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3845295731253549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.018963541417965857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09621687472505058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.186134055012809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9190123780150888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06816812570334993, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.395483009258442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09722040460710746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.761190011584848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6613954453409631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.100985318581253, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5739215487853504, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.443936741994201, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3622804920958972, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.130809577253968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46205634581448596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4579032915434227, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6863351214539093, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30479866226907687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28231929952269363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5277205447717122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6771725227049179, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5353706839541506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4581660531633329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25773842788660617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16586551858472218, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.801507345852984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12293186820731841, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1876330139705584, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.78962602149821, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.57469595682351, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7723086348175666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5200202170593811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3622804920958972, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14331600255115998, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.692168275592494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2019456717455927, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30479866226907687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7760226412204929, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9303721241007471, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8002651590826682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9788159789364979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5552709757289276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.175559850597081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7529106106990171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3858041683734758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.728005858431535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4876872067025098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8063002820788493, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.57469595682351, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10674855605578104, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12831583440502226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3906690682792537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.306420585844996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.748135908105086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9449728901506158, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42876839717788245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28231929952269363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.017344444234486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.348405280980118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.101326355893808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39907509794442964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3429719604841166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34911935678608974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3015443101174375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9291721107895865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.476835992153566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7447316774513009, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.986291969095802, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8452159830841268, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6748786720846386, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30865913326728234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10607711617526927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.748135908105086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.42461330661955, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5601736930951944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1291681177969737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20472434708648246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5940607365111249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.581092310220833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4797577898800516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6849918703592404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3002205607311457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.035057771561662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3101580917784146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0051650192503172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.15589402726522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.139459669672963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.043517589624636366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9241416126058186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3808379980779817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23586481708917514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.827375359965794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.38569380061992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5178835088772222, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2976929785226212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1818101392160267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791887767841706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5063845374149416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.581092310220833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.470663805493513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5109089271667294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5013974788482367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7430135347304472, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3101580917784146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0051650192503172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.229430923525286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5966543768343242, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.043517589624636366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9241416126058186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02145415455830968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11023678887415443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.690761158025766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.38569380061992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9062533890757669, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5601736930951944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1291681177969737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6640408347347367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.675446649690771, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.581092310220833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2292138505725667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9850577510820642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4081075636399669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.035057771561662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8507806171923904, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8873592099189165, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.22826951975454, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.430919238858302, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.043517589624636366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9241416126058186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3877534084621834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17872574939445407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.547243413011667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.38569380061992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4672791771127388, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5601736930951944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8032053444364862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4082153308085935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28619022663361815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3529492884580747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7880631349951517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5109089271667294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1769819051958728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8469986277385327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1312017351341077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5698983638477695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.479535730795398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7194891728984694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8915918358324886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9241416126058186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26606724292419703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2666776158019477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.547243413011667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.936518173404286, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6601128769196329, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5601736930951944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2760982716603952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2588137218686566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5940607365111249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.927469060760833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4797577898800516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5945474405962767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3002205607311457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.035057771561662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.552131557617122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8095372328893824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 6.002466514642072, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.139459669672963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.043517589624636366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6381909069183003, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9742210816483468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17872574939445407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.827375359965794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2540081687879, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.021917782348019166, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5601736930951944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1291681177969737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20472434708648246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4753770447053403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.581092310220833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5848050731541563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5109089271667294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5013974788482367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.035057771561662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3101580917784146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5455861964564017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.592735346895098, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.139459669672963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.043517589624636366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7852513396152587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.665099783028487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23586481708917514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.827375359965794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3837685006382439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5178835088772222, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5601736930951944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1291681177969737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20472434708648246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7540395988259612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1874474266491455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.644811611884041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5109089271667294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5013974788482367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.035057771561662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0854587012514223, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1074495914721687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.587788043670029, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.139459669672963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.043517589624636366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9241416126058186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5242681480456058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11023678887415443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.690761158025766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.38569380061992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05416925502614239, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5601736930951944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9478459947938958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44264579663067305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28619022663361815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.581092310220833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0727324260679523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6849918703592404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1769819051958728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.035057771561662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1312017351341077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5698983638477695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.15589402726522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.139459669672963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.043517589624636366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9241416126058186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3808379980779817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32505637680344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.987447997294262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.936518173404286, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0074490641693834, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5601736930951944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9478459947938958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44264579663067305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.061121102596782495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.581092310220833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.135544849124934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6849918703592404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3002205607311457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.035057771561662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1312017351341077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1342575827113923, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.15589402726522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3163423236972909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.043517589624636366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7901349498372214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3808379980779817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23586481708917514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.322251632434395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6029266888702958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0074490641693834, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.509628568380272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1291681177969737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4082153308085935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5940607365111249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.055840682435314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7880631349951517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5109089271667294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3002205607311457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.178519703155311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3101580917784146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0051650192503172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.479535730795398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.139459669672963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8915918358324886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9241416126058186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3808379980779817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4172783685627637, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.547243413011667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5371848022228944, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5178835088772222, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5601736930951944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9478459947938958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44264579663067305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.061121102596782495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.581092310220833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.135544849124934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6849918703592404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3002205607311457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.035057771561662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7113965307068137, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5698983638477695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.990387813913526, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.139459669672963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.043517589624636366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7901349498372214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3808379980779817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23586481708917514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.218175972150847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5198608072150568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0074490641693834, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.908385517520117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.953421731926416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7429355636101209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3204189623470708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.769004686080766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7591234368092019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7852838679053823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12040082042762554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9510079447799051, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3605610870008575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.307648636899806, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.957883347131748, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8769751023682455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.043517589624636366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2561821440050658, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5242681480456058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.004985385520203556, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.389524940689266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1346496526279295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4615742983299187, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5601736930951944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9478459947938958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44264579663067305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5940607365111249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.581092310220833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4797577898800516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6849918703592404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3002205607311457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.035057771561662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3101580917784146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1338765757555247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.15589402726522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.139459669672963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28794592938107155, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7901349498372214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3808379980779817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23586481708917514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9853065878952583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7846833617229156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5178835088772222, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5601736930951944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1291681177969737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44091300688457136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4902520849067677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.581092310220833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6539049606415532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5109089271667294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12040082042762554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8999139730775452, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8767183629330733, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0051650192503172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.15589402726522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.139459669672963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.043517589624636366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8577656513622476, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02145415455830968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6605222060459457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.0322139859487045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.453444644793527, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22667759266248183, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5601736930951944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8870619644579038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44091300688457136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10840066311854055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8545513935914077, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6539049606415532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5109089271667294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3002205607311457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.035057771561662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1312017351341077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5698983638477695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.949957422460859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.139459669672963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.043517589624636366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7901349498372214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3808379980779817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6143178722815605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.33624824322265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6029266888702958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5274536996786784, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5601736930951944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2209908562895433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4082153308085935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28619022663361815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.581092310220833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7880631349951517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5109089271667294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1769819051958728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.035057771561662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1312017351341077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8379263064197202, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.479535730795398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.110266438449815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8915918358324886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9590920697901535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7308671215070199, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7106420858598086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.547243413011667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.936518173404286, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6601128769196329, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5601736930951944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1291681177969737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42896669445682906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28619022663361815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.813635234609173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5323587668858626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6849918703592404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1769819051958728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2025343203980559, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8496810130456356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5698983638477695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.15589402726522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.139459669672963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.406977025153531, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9241416126058186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7308671215070199, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27374934241194576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.547243413011667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4070049266812534, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5178835088772222, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5601736930951944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6912394435188598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44091300688457136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3204189623470708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.581092310220833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7625550942887511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5109089271667294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12040082042762554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.035057771561662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3605610870008575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1920297751241744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.587788043670029, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.139459669672963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.043517589624636366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8577656513622476, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02974517356611267, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.004985385520203556, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.0322139859487045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1346496526279295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22667759266248183, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.828578497618748, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.627718688228757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.347416532528757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4206534746240633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8718619444477904, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7061021310334283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5633109911816406, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23490580783451187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.8554189234405554, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.066576538551093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7002228959196211, enabled: false}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.048955146328913735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6244322696410246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.781116872867528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2636105152614954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8515251382992708, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0748069712809993, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.545704288364928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1292574990781266, enabled: false}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3707337405094658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3111493222049169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.548178868014072, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2811441808920188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4645674047975608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0881684709724855, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8232752234214833, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0476450624194182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4894153010230595, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6277079223676848, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -6.040131989343109, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04784631809067075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1968010960368176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43167269921267304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6523130989462682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8039974923345814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.000609591688868, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.925169135051615, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5285483747881643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4182413015922404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6838045341175841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.936777242887905, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.588355868926693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16679577826164427, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.667889729135445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.926831736886029, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3715328897894735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26529096519760387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.018119367557514, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3726809983186954, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2701362965001908, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9649535636524307, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17144734288175612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5795452151634475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5885282748527776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2921024781185636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0366885113413393, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0944313341734841, enabled: false}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0196639662044413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3987711076832392, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3517092430155455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3565158227896263, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -6.675809726645069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8799789282163717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.032743467409065086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2851071948007609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.850025647396505, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2037420678251083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.274433733127193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5051933349872938, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0068956831293747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2406784599914071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.935474591190139, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33291221695434425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.230655147973097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5488464276258063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7175125991521025, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.889597371663996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7692721766800676, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.028154684519947, enabled: false}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5264828580486496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.29793341225568537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.684786056230633, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6986372478138705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0006754555313288613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48334432572628705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46253791871177563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1023959551068472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.189049015799857, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49862107870043176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.334238196839511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21760592553807334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9834680067876131, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.124942251934548, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9299618117294607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07362457496608854, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1009256887332977, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3257684766117994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.056503445736787894, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3573374006488993, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.051785655790597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5563580712538334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.903058726006608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4010407997882464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5945911457649047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0780039070834158, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -6.071792205803597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4739174152333565, enabled: false}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.706419528083146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2518047763088824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8837024774290331, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0977110246902764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.560398153959191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9745926101350583, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.444170575513943, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.463615291742868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067270332554701, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07945582493126546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.463607390454933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.737653356560393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7777504336621728, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7286419901074532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9608151424070867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3725116108054431, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5407637944624275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2995204738937391, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5399011793019522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.455166340611872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5410227334487134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.222285063445231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8264812621709501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5710550534617052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3462774727718225, enabled: false}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3163284217690386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7969335460065603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8016461439475806, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3342187894418553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6655113757790287, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.00832235220786, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.008202574974914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02609640758224796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4366949053354219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.89670639830829, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2631505189885288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.943570097548758, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.642676050942259, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3099547887940552, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5794225830575823, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.449440599218806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.267163448206891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30565748198287057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1738665891750103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34812392362018346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9452786115412055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2802506520067953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.226020786727032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9715967138659816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3404650246120355, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21020175190685517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1631454289419538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.030440596940740416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9237168022567838, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.02272334132634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9318670735254072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6727533944417572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7453651789881477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22206705880998123, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5618435489111002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7843915267419854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7312154467032206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7513226669388338, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.793794299282787, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3757463998614452, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.367793022670943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3680445967885881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1777877725222834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.881836908373878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.781027557452615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0069513648209956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3141594257986413, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1133308439193066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.592017843538666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.768653432205769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2815856288761399, enabled: false}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7942312685162212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5927429438896663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7265861213973082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28190402242476054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5813842627917953, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7019186898175117, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6581648793506856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35303870408397797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.656729036454055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1961650798385277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7332373987989802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5836131669419428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6946893906628477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8178399262622935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.402782765781423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6124371201243135, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8282376294782683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3655018046596725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.773741892746897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4761874522663989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6606364139665694, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0255393841648703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2436939808724867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0878702128540496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5836131669419428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3429719604841166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6946893906628477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.473450437360561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8634190083419915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9857772030737172, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.792557181246794, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.180678961739858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3428711087218801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8282376294782683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3655018046596725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.899985399642601, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13258616901075398, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4539428588187563, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35303870408397797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.656729036454055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5875013871679647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1961650798385277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0602654099974456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.734875007129153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4045836754084335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8178399262622935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8796305583041321, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.402782765781423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6124371201243135, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8282376294782683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3655018046596725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.192283340310723, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4761874522663989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6606364139665694, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6711804013200902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6955019006998517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1961650798385277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07366150808929217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5836131669419428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3429719604841166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6946893906628477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7551932654073272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.990005145001962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8634190083419915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.402782765781423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4813302094753253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22545199775261238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.7768166267509233, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22773505573338537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13258616901075398, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5919210145583331, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6711804013200902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0054052418230188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6793252052782992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5604781209388179, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07366150808929217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2570934874831323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4113494270485788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4812184561142467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3536829792850196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.990005145001962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3342143109985303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.402782765781423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7748249252087602, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19686833160904105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.7768166267509233, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22773505573338537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2136160859476077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.044001313818265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8465707376573047, enabled: false}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0255393841648703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.013542895309851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07366150808929217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08563927886266776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3429719604841166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6946893906628477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7551932654073272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.556076709052764, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8634190083419915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.402782765781423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.180678961739858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19686833160904105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.887273711686658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5540573165167624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2136160859476077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13258616901075398, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14045249560422465, enabled: false}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35303870408397797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.656729036454055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3547318019209322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1961650798385277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2802385136187155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22148220516186645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.091478762405075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6946893906628477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8178399262622935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6607027132978844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.402782765781423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6124371201243135, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1933630162504563, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6900893942906988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.773741892746897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4761874522663989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6606364139665694, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6711804013200902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.656729036454055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.557468632535581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1961650798385277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7332373987989802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9100578512191926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6946893906628477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8178399262622935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.990005145001962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.402782765781423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6124371201243135, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3655018046596725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.773741892746897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4761874522663989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6606364139665694, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6745369868793325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.747203879143055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8657523085125176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07366150808929217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10067822503967427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6946893906628477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7551932654073272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.556076709052764, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8634190083419915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.402782765781423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.927749971805717, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19686833160904105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.997793674265227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5540573165167624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2136160859476077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.539900372975963, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24085342803243534, enabled: false}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6711804013200902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6955019006998517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28982049202026783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1961650798385277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4602854804231622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5836131669419428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2652999214787535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9106333253225398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8178399262622935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8955481070589446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.402782765781423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7748249252087602, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4331238024311412, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22773505573338537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.773741892746897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5664019943983822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5243723026508479, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1126111899535554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0255393841648703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08986876675293387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33839111831857993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3429719604841166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6946893906628477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7551932654073272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.556076709052764, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8634190083419915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.402782765781423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5012222847806727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19686833160904105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.833811796416949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5540573165167624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2136160859476077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04662768101393598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14045249560422465, enabled: false}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6711804013200902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5231605206034838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1961650798385277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2928980287639553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19718379613700876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.012858416793882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8178399262622935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.990005145001962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8955481070589446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.402782765781423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7748249252087602, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8877135093028936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9072317281434921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7781528623540157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.044001313818265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5919210145583331, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0255393841648703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3196455951144184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8743224970050607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0732251782278324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3429719604841166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6946893906628477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5648584282492554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.990005145001962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8955481070589446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0768669606129957, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.402782765781423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.180678961739858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3313862463368018, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5911250271833078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2136160859476077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13258616901075398, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5139460735677108, enabled: false}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35303870408397797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.656729036454055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.613070533050189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3136760786910602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3429719604841166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9600131858404877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19635385140471917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.556076709052764, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919522516424598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.402782765781423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9918981836361715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.7768166267509233, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8909138421754035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.21464355576681, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4761874522663989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.913725821437793, enabled: false}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2865570419079009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6955019006998517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.760040647675647, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7332373987989802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5836131669419428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4621654800757721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.764459661255038, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9757591177264603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.990005145001962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8955481070589446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.402782765781423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7748249252087602, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7935695192378217, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2696636896840128, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.044001313818265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5919210145583331, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0255393841648703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.938366163142639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7332373987989802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.559473737607298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7551932654073272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.990005145001962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8634190083419915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6872027473540465, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.402782765781423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.180678961739858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19686833160904105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11594956721395744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1786283906831683, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5919210145583331, enabled: false}
species:
  - id: 62
    best_fitness: 10
    last_improved: 70
    created: 55
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10062, 10063, 10064, 10066, 10068, 10069, 10070, 10071, 10072, 10074, 10077, 10078, 10079, 10081, 10083, 10094]
    representative:
      id: 9997
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.43136124861435443, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5914040863220713, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4093946787714895, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.07067469068452162, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.3082750321964416, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6488000848150169, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.029997177853275, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4306253490242014, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5351238636699828, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.556076709052764, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8675167569753508, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.7978556100914782, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5106244716432051, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.07729595629943564, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.19686833160904105, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.603211589308702, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.4812476367498006, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.6756373709062538, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.118657302166364, enabled: true}
  - id: 99
    best_fitness: 10
    last_improved: 93
    created: 91
    members: [10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10095]
    representative:
      id: 9940
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.42876839717788245, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8867666554657733, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.348405280980118, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.520578707039214, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8211706988483698, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5098759196030032, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2989104185233515, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.395483009258442, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.45579220286776767, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.761190011584848, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8741644043814177, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 4.580938270583062, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8452159830841268, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8942228786740999, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.20568582835101312, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.2224038717549544, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.06490119899874436, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.748135908105086, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.9449728901506158, enabled: true}
  - id: 104
    best_fitness: 8.32894891315426
    last_improved: 96
    created: 93
    members: [10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051]
    representative:
      id: 9977
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.985127144509322, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1291681177969737, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.20472434708648246, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7422516684993163, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.581092310220833, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.4797577898800516, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5109089271667294, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7933219379088714, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.9893865810698776, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.1312017351341077, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.42587161217754904, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.2539692487035055, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.34102285294674, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.043517589624636366, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.562734273975393, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7308671215070199, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.004985385520203556, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -4.547243413011667, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.38569380061992, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.47401958828200996, enabled: true}
  - id: 111
    best_fitness: 10
    last_improved: 97
    created: 96
    members: [10061, 10065, 10067, 10073, 10075, 10076, 10080, 10082, 10084, 10085, 10086, 10087, 10090, 10091, 10093, 10097, 10098, 10099]
    representative:
      id: 9907
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5280080772874256, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9654064462060687, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2761728351763644, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7618427885410783, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6042747115116358, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.43861429016410847, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7654054268142325, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8001954768397439, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.909580452002745, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5950719464288734, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7297334356021736, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.8757492944858671, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -5.5069025712052575, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.0177830836621165, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9777767025860327, enabled: false}
  - id: 114
    best_fitness: 6.751606492250157
    last_improved: 99
    created: 99
    members: [10088, 10089, 10092, 10096]
    representative:
      id: 9914
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.35303870408397797, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.6750771598741763, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.3743133193752739, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2771753787032702, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.643603421806313, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6020127321104669, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6023691740198385, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2733871967958614, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8178399262622935, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9728546458953244, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.0542659838962933, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.9093614227489626, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 5.069007171177673, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.718856405447849, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.005235225080492345, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.8418664328041077, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5759579785494146, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -6.674506900999871, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.30292191854663275, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5609396979649155, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 358
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1897815491386834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1014984128032705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9159216599833393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27201792659207025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1103513914530696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.026498042324092363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.588774482604927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17616564968123027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8347524834769352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6428190166425325, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7293434370091397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1518656155562872, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9850236065032631, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4914855640781244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06925076173372435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20949419492651944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0849415508872096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3660202487809674, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.114949908285964, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.006617000586888855, enabled: true}
history:
  - [0, 0.021009251541871433, 0.0002911567176472695, 0.0021909050531427996, 0, 41, 3, 5.7, 20, 0]
  - [1, 8.991464056831164, 0.20999930373966116, 1.2222143872306657, 0, 196, 5, 5.7, 20, 0]
  - [2, 9.50960720329224, 0.6078503562544588, 1.9462806197067601, 0, 240, 6, 6, 20.01, 0.01]
  - [3, 10, 1.3413167489803934, 2.7396168070967035, 0, 358, 5, 6, 20, 0]
  - [4, 10, 0.8536288707652523, 2.3061345256616157, 0, 400, 2, 5.7, 20, 0]
  - [5, 10, 1.2505031625138123, 2.412971919033821, 0, 500, 2, 5.4, 20, 0]
  - [6, 10, 0.984978135490193, 2.168125997980327, 0, 600, 8, 5.7, 20, 0]
  - [7, 10, 1.2221370167670882, 2.460505563125387, 0, 700, 8, 6, 20, 0]
  - [8, 10, 1.165111419989537, 2.1749606709792992, 0, 800, 6, 6.3, 20, 0]
  - [9, 10, 1.3349185612187455, 2.2082328410648273, 0, 900, 5, 6.3, 20, 0]
  - [10, 10, 1.6936366367061197, 2.8183793281321274, 0, 1000, 5, 6.3, 20, 0]
  - [11, 10, 1.3416453460231532, 2.503091542548665, 0, 1100, 5, 6.3, 20, 0]
  - [12, 10, 1.3918239337105747, 2.533714227843671, 0, 1200, 4, 6, 20, 0]
  - [13, 10, 1.6752732658234473, 2.575405442071515, 0, 1300, 4, 5.7, 20, 0]
  - [14, 10, 1.282288614168844, 2.197272880336314, 0, 1400, 5, 5.7, 20, 0]
  - [15, 10, 1.3599365846388718, 2.3260082068886936, 0, 1500, 9, 6, 20, 0]
  - [16, 10, 1.5708900620462407, 2.2925860087255954, 0, 1600, 11, 6.3, 20, 0]
  - [17, 10, 1.8825065581725113, 2.572335701714558, 0, 1700, 7, 6.6, 20, 0]
  - [18, 10, 1.4266210809625535, 2.376273159241169, 0, 1800, 8, 6.8999999999999995, 20, 0]
  - [19, 10, 1.7376601194423444, 2.2321351710752695, 0, 1900, 6, 7.199999999999999, 20.01, 0.01]
  - [20, 10, 1.6150027879184423, 2.495731023832019, 0, 2000, 7, 7.499999999999999, 20, 0]
  - [21, 10, 1.6052253956185583, 2.5261725862034154, 0, 2100, 5, 7.499999999999999, 20, 0]
  - [22, 10, 1.2303671018151503, 2.3345589300680443, 0, 2200, 5, 7.499999999999999, 20, 0]
  - [23, 10, 1.039835803409024, 2.0384061946693652, 0, 2300, 5, 7.499999999999999, 20, 0]
  - [24, 10, 1.5483494005767502, 2.5792867606301217, 0, 2400, 6, 7.799999999999999, 20, 0]
  - [25, 10, 1.4118466550943256, 2.490496996774179, 0, 2500, 3, 7.499999999999999, 20, 0]
  - [26, 10, 1.4306967686906882, 2.433314723005364, 0, 2600, 4, 7.199999999999999, 20, 0]
  - [27, 10, 1.83650387637702, 2.58342659759607, 0, 2700, 5, 7.199999999999999, 20, 0]
  - [28, 10, 1.5246373597372653, 2.672805939014618, 0, 2800, 5, 7.199999999999999, 20, 0]
  - [29, 10, 1.2065270276694822, 2.244215360860631, 0, 2900, 5, 7.199999999999999, 20, 0]
  - [30, 10, 1.5053959971377993, 2.6296910761759733, 0, 3000, 5, 7.199999999999999, 20, 0]
  - [31, 10, 1.379220580024274, 2.56195842944812, 0, 3100, 4, 6.8999999999999995, 20, 0]
  - [32, 10, 1.6758391825803884, 2.5914649877647937, 0, 3200, 5, 6.8999999999999995, 20, 0]
  - [33, 10, 1.4375718207290347, 2.6308108573621776, 0, 3300, 6, 7.199999999999999, 20, 0]
  - [34, 10, 1.8707780911779799, 2.9593434506462595, 0, 3400, 5, 7.199999999999999, 20, 0]
  - [35, 10, 1.5447551260187924, 2.778212444689584, 0, 3500, 4, 6.8999999999999995, 20, 0]
  - [36, 10, 1.570460182146902, 2.6129943291888145, 0, 3600, 5, 6.8999999999999995, 20, 0]
  - [37, 10, 1.4584372962025955, 2.65492142564061, 0, 3700, 6, 7.199999999999999, 20, 0]
  - [38, 10, 1.650505742148554, 2.7102828127091536, 0, 3800, 6, 7.499999999999999, 20, 0]
  - [39, 10, 1.9168665665802433, 2.654677364651526, 0, 3900, 6, 7.799999999999999, 20, 0]
  - [40, 10, 2.1904846816711196, 2.9525764202069333, 0, 4000, 6, 8.1, 20, 0]
  - [41, 10, 2.013337484557913, 2.881906910266461, 0, 4100, 5, 8.1, 20, 0]
  - [42, 10, 1.5697124651537784, 2.7609898801289754, 0, 4200, 5, 8.1, 20, 0]
  - [43, 10, 1.4006469526445118, 2.4568219186611366, 0, 4300, 5, 8.1, 20, 0]
  - [44, 10, 1.3173671343806936, 2.3706266029651877, 0, 4400, 5, 8.1, 20.01, 0.01]
  - [45, 10, 1.4835985372072455, 2.6902474288415203, 0, 4500, 6, 8.4, 20, 0]
  - [46, 10, 1.6837137746839042, 2.465432086090447, 0, 4600, 5, 8.4, 20, 0]
  - [47, 10, 1.3616045547285607, 2.4041167446796727, 0, 4700, 6, 8.700000000000001, 20, 0]
  - [48, 10, 1.7971237102365611, 2.663253629492586, 0, 4800, 5, 8.700000000000001, 20, 0]
  - [49, 10, 1.4573137953299342, 2.517881111564336, 0, 4900, 5, 8.700000000000001, 20, 0]
  - [50, 10, 1.1174972349822196, 2.0931842206546234, 0, 5000, 6, 9.000000000000002, 20, 0]
  - [51, 10, 1.274391554798391, 2.2140040067133766, 0, 5100, 3, 8.700000000000001, 20, 0]
  - [52, 10, 1.6806124229900465, 2.2495129283018627, 0, 5200, 4, 8.4, 20, 0]
  - [53, 10, 1.8862921546150218, 2.7253731107718577, 0, 5300, 6, 8.700000000000001, 20, 0]
  - [54, 10, 1.573053209330717, 2.4576393927583564, 0, 5400, 5, 8.700000000000001, 20, 0]
  - [55, 10, 1.5080357494790328, 2.585800464151909, 0, 5500, 5, 8.700000000000001, 20, 0]
  - [56, 10, 1.7376002467252698, 2.296514697118941, 0, 5600, 5, 8.700000000000001, 20, 0]
  - [57, 10, 1.8385697891090802, 2.6441511507168047, 0, 5700, 5, 8.700000000000001, 20, 0]
  - [58, 10, 1.4770315213685843, 2.3980247643370527, 0, 5800, 4, 8.4, 20, 0]
  - [59, 10, 1.2459980461539482, 2.4151515871313816, 0, 5900, 3, 8.1, 20, 0]
  - [60, 10, 1.2008513071488722, 2.115231667976301, 0, 6000, 4, 7.8, 20, 0]
  - [61, 10, 1.0100930595808837, 2.2016045194516236, 0, 6100, 7, 8.1, 20, 0]
  - [62, 10, 1.037783761550338, 1.8728350475901023, 0, 6200, 7, 8.4, 20.01, 0.01]
  - [63, 10, 1.07858837337667, 2.0981217388512468, 0, 6300, 7, 8.700000000000001, 20, 0]
  - [64, 10, 1.269539253496851, 2.15511882965514, 0, 6400, 7, 9.000000000000002, 20, 0]
  - [65, 10, 1.0112125054094105, 1.6925060337731364, 0, 6500, 6, 9.300000000000002, 20, 0]
  - [66, 10, 1.3552130707793244, 2.3625557703665137, 0, 6600, 5, 9.300000000000002, 20, 0]
  - [67, 10, 1.2998035741688263, 2.29799316459377, 0, 6721, 6, 9.600000000000003, 20, 0]
  - [68, 10, 1.6141014977103887, 2.253371937943633, 0, 6800, 3, 9.300000000000002, 20, 0]
  - [69, 10, 1.388949400232702, 2.3107222529108533, 0, 6900, 4, 9.000000000000002, 20, 0]
  - [70, 10, 1.2037192496958578, 2.0606854427643406, 0, 7000, 4, 8.700000000000001, 20, 0]
  - [71, 10, 1.4577812397819927, 2.1822818040250263, 0, 7100, 5, 8.700000000000001, 20, 0]
  - [72, 10, 1.4432457532262464, 2.567277134406182, 0, 7200, 4, 8.4, 20, 0]
  - [73, 10, 1.7928320699344837, 2.765842638943207, 0, 7300, 6, 8.700000000000001, 20, 0]
  - [74, 10, 1.2820084213448186, 2.470405396428608, 0, 7400, 5, 8.700000000000001, 20, 0]
  - [75, 10, 1.726342489788833, 2.475279582700201, 0, 7500, 6, 9.000000000000002, 20, 0]
  - [76, 10, 1.8847577589869022, 2.664089293604278, 0, 7600, 4, 8.700000000000001, 20, 0]
  - [77, 10, 1.221663712535625, 2.24734515180328, 0, 7700, 8, 9.000000000000002, 20, 0]
  - [78, 10, 1.4099051955675501, 2.256764488474668, 0, 7800, 3, 8.700000000000001, 20, 0]
  - [79, 10, 1.8570346991485913, 2.513505924450708, 0, 7900, 4, 8.4, 20, 0]
  - [80, 10, 1.367639914062705, 2.3402386491361122, 0, 8000, 3, 8.1, 20, 0]
  - [81, 10, 1.4097395295122355, 2.4424455965594873, 0, 8100, 4, 7.8, 20, 0]
  - [82, 10, 1.1809937048789694, 1.998435752842213, 0, 8208, 8, 8.1, 20, 0]
  - [83, 10, 1.6733051608337768, 2.23913659755095, 0, 8300, 7, 8.4, 20, 0]
  - [84, 10, 1.991750881537989, 2.8016535430043654, 0, 8422, 7, 8.700000000000001, 20, 0]
  - [85, 10, 1.391260504219332, 2.408918722438876, 0, 8519, 7, 9.000000000000002, 20, 0]
  - [86, 10, 2.2121640362032706, 2.6346850820572536, 0, 8600, 6, 9.300000000000002, 20.01, 0.01]
  - [87, 10, 1.9278322676441924, 2.817491487288566, 0, 8700, 4, 9.000000000000002, 20, 0]
  - [88, 10, 1.6153785192020438, 2.355432082947751, 0, 8800, 4, 8.700000000000001, 20, 0]
  - [89, 10, 1.80541481900155, 2.5426003966612365, 0, 8900, 4, 8.4, 20.01, 0.01]
  - [90, 10, 1.7053712806706756, 2.6154177813876966, 0, 9000, 2, 8.1, 20.32, 0.32]
  - [91, 10, 1.2830437149787577, 1.9467928824442404, 0, 9100, 5, 8.1, 20.22, 0.27]
  - [92, 10, 1.6558698716076938, 2.2515245530674104, 0, 9200, 4, 7.8, 19.6, 0.03]
  - [93, 10, 1.2226868218717564, 2.1835262014483408, 0, 9300, 7, 8.1, 19.59, 0.02]
  - [94, 10, 1.675698972529711, 2.4417295182476018, 0, 9400, 8, 8.4, 19.83, 0.05]
  - [95, 10, 2.1032065465659953, 2.6274421706978406, 0, 9500, 6, 8.700000000000001, 19.75, 0.01]
  - [96, 10, 1.4595389030969086, 2.2082834383803607, 0, 9600, 6, 9.000000000000002, 19.75, 0]
  - [97, 10, 1.9904709051454006, 2.6962385856502484, 0, 9700, 6, 9.300000000000002, 19.81, 0]
  - [98, 10, 2.0080923172802785, 2.4058452047582253, 0, 9879, 6, 9.600000000000003, 19.93, 0]
  - [99, 10, 1.6418232468001, 2.4637484507422034, 0, 9900, 5, 9.600000000000003, 19.88, 0]
# checksum 1dc273de0069ddec
