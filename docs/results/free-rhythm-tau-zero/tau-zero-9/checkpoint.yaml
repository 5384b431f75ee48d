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

rng: 8292856611773965882 13343158296678742559 3928383718749480404 176837392789142191 9254492863716738529 1790036758799471710 3392157508926754747 265704098234638955 7860917306814509863 1544894919884993731 15067264186618856481 3874274256360310485 9622918297316087818 10244966960630984491 120108218215050070 1353765236279009204 15488700677398601588 12412957448426072345 14795384176650678753 4482252455478264521 9853208632840263532 11292320792602076607 11582583682862983591 10271258413268942343 9988001054051385504 10450910341587350217 10884122024459016026 2894642195820817938 17054678808223838167 1093802517665428525 3478376963768163266 10726321546997417146 11110303220026077030 10990642162892394464 17744211188464042530 3848645081235098232 2608454316437616147 13729967190331684740 16377803846189559159 18432921956723182096 12630933622870346398 3078904545502835782 9348386437412524324 3220850983765599271 5436735567910043379 1771220900464744201 8669416467252604300 12900804002194339420 1740635905273792185 13924926766105360288 1806299551691270177 15021949732635680349 8297408379024731872 13846282154504966231 203176027979122989 5498831760458510691 4925840182288468601 10137782180406490026 1352992143889287146 14947880803210558186 18190498360385758359 18227924274743728342 15355990708693471759 15219604203512571090 1623911772154812417 13313628521601842620 12702620532260493325 17582634561445700616 3753524383997573584 13733169975728348257 5083496750505454132 9462455974577573733 8186414341651848742 6938339524786209213 6004717900206738062 3813358248812245554 16374375418168359776 17335925792413937019 4638302874228908876 972328342510650020 16145650922916720219 16382605698604639696 9313135937032514261 7487548266768556252 9071891146587591535 10557649601505705047 14775979643400806111 10677340417256964131 11198427627511413317 13867595789567905684 1422841599603997039 9781938690928385719 10321876145937765562 9477341502983511307 242925169774854747 2710048311931851269 15522542800185758033 1299803752466437871 3181088127733079893 10877722843175999260 17183681342285263338 18033960687117626976 10766516140241654248 2021640690780853058 15733206192409842317 14175487885427687208 10761273313071897155 6606161592859878254 7464437417808602540 11400088335096996301 17743221302938409612 4564866364948776376 3442633283845941438 16205865627685811193 4452158842414623567 9317899115823624467 18110511633670612005 4294485952583521397 17637905052456748144 12009773433343908877 14563733338932169777 93543622204829201 12144099748746138408 3744878546981111359 27483283313257057 14855497585136057016 12596407989935986022 13947755083274667722 6444455059984881483 4674576859608486748 16892988444658631171 14546363924469199910 15898964684683334372 3323243993478564156 694519705243473816 2183856406749459087 1034694748674726527 23252058202349787 9018618248243004787 4492340543019697692 8807723764754861741 8094910539459397374 9866792543585014582 8763661810618377317 9838218288386099165 15627845414974686528 10757268288423870760 5021055513040311559 14412814068232342685 12521901318903815009 5123373263719366973 4937314899865224461 1684951722195676226 7926503464538154877 8608748284618805817 6216336073804875045 15844925496415137529 15219917423607087202 16180628360431940489 4373443084014056549 3364756392191459099 3788072310940057386 8761742470731726914 6946536613349082067 8410136086496882437 13002782165857096259 7275774182043844161 6485606594208679309 354308425628717126 3282771757065384484 15426397562142656740 14973771839279113385 11945856408472022309 852464502619071494 7106008939194920957 345064686731590212 9908357356942255375 10025295981509000148 7897083856045977063 1710239198605428612 15872505828417881229 2263164474787224564 13131407890410148594 7832053577547460502 17362055631005279812 16437585438072277424 217950798634701830 2519565989206908168 15177327373149615128 4364174072613846813 3227408621266255121 10958198057723815856 14764274030188151894 1602699940255611982 4859302080933126046 9251462607750537647 11736265990037202627 16785347223955088770 2050624358959868865 15969013149100271059 11784525976683881705 583201973883526033 6182913064176918499 10951371794041013721 6663849631412867576 491656791241111476 3430739923969691692 2372536414644982217 713622329393758438 15009457944076817455 16388285178001114468 1686047810545472058 7666574147724078056 1415454805703800781 3903960132355371430 17652835000039069714 3349228993066925848 5329154050695995885 18007410570109702967 18374840568357838780 18415427946070586411 15789196747527473714 1440546737576337474 2144183999108975961 3436430336109472001 6505235628549031895 16746577761571282402 13272064367422725558 17210012391042141587 7181664737769079020 6739799566566195670 7811324095983373861 1857006557393842204 134709067217726402 10161762852840114354 15004834302641567077 4058346983083243236 16834043428895793593 3012654291110003806 9919831847070623926 13864480659830500554 1291046858889000081 16421522252526143989 8329543477316738689 4761438898901063489 8293238339730515724 5389673190596749163 3603438425990984297 11722742096801406558 11508387381334584672 5538851238336397040 8963062312843310411 6733210446583489500 14135320677268529068 9984502077258574594 3451389043448387485 16959732491123359385 17843262370061674561 15724380361070303097 492749831054711981 205175121636441614 5331049360268917764 3656420606369086710 10832722199439244902 18013132440316012848 11333764690449032598 11020940388216718341 15582302253919142390 10248282137870337910 15039591591693671593 9778075541497397259 17006977926416538214 10064043824426611022 8612945901148743551 2621588130299546562 12621230467826018955 821452607548786526 7943251764042796598 7030454082086912090 7073991261701562680 15632382729638783426 17330660160992182198 12819343689387520155 3306967774022036647 4986848364567907772 15324467088994601301 9285537625443458788 14669581035972873983 12893435488025788451 3234342294212218189 4816180732905322840 16211619979294907807 3712074179626424586 16428187934201380642 9260005506050472547 4108150097666902517 5350142018321073915 3424439020751014617 5048972885142864769 4123958311449403492 5400484825575410188 2684540751585800987 7896334653927559392 14374050737278474870 2868692117970139928 4501625650218179462 9224425955934309786 6318230322664103457 4405996805551091982 8761904745035150075 17146386945672473350 8109477330936837688 131
next_genome_id: 10100
next_species_id: 151
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 6, 21], [10, 8, 23], [11, 7, 25], [12, 5, 27]]
  splits: [[0, 8, 10], [1, 7, 11], [3, 5, 12], [4, 6, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2920346433003114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.281018790535943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3550058615256787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067048418246006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.936154037029425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7068993033357066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8678254268638134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28020345375515743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0405904251413154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.448685798049763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8564068673727288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3755151226033444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.252953835677753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6407662369192484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.682745717119526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2853384487837707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21666755632772383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06983355348630793, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5032188949793452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.186378886971374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3550058615256787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067048418246006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.936154037029425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7068993033357066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.093156243310768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28020345375515743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0405904251413154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.448685798049763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8564068673727288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3755151226033444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.252953835677753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6407662369192484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.682745717119526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2853384487837707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21666755632772383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08171403495116869, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2920346433003114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.281018790535943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3550058615256787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067048418246006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.936154037029425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20892706761320723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8678254268638134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28020345375515743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0405904251413154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.072483992710999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8564068673727288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12901176914653018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3668127318041488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8582966901792519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.682745717119526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5231338682896183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910901399684472, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3039769399116904, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7719322321652532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2920346433003114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.281018790535943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3550058615256787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067048418246006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.936154037029425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7068993033357066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8678254268638134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28020345375515743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2000434035852798, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.448685798049763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8564068673727288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3755151226033444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.252953835677753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6407662369192484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.682745717119526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2853384487837707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21666755632772383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06983355348630793, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6689697926057638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.281018790535943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3550058615256787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6846857319745727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.936154037029425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7068993033357066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8678254268638134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28020345375515743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5774187522039881, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.448685798049763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9402403918767985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3755151226033444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3855432586524092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9348239620988112, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.682745717119526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3359768245606757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9594175423034081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21666755632772383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8610078384905583, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.340938986807376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2920346433003114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1071944145272365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.254148766406155, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6373321678643582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5732414971529853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20892706761320723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8678254268638134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8891497853511192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0405904251413154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29959082036078843, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8564068673727288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12901176914653018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3668127318041488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8582966901792519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.682745717119526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5231338682896183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9495514471645468, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5500207106775827, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2920346433003114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.281018790535943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3550058615256787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067048418246006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.936154037029425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7068993033357066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8678254268638134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28020345375515743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46827491184271874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.448685798049763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.988728814641681, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10464382718096044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.419748778944576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6407662369192484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.263477027318593, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2853384487837707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21666755632772383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06983355348630793, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3124646816073349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.281018790535943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3550058615256787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067048418246006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.851430030499209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7068993033357066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8678254268638134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28020345375515743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0405904251413154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.448685798049763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6142804877942354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3755151226033444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.252953835677753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6407662369192484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1131783452871726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2853384487837707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6635864168001808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.010358579799907439, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2920346433003114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.281018790535943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07212992730462758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6373321678643582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5732414971529853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28126707102938187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1313098871723715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3766959654608875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0405904251413154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.448685798049763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8564068673727288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12901176914653018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3668127318041488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8582966901792519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.682745717119526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5231338682896183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910901399684472, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8879528341612175, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2920346433003114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.281018790535943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47346939767375806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7982345703936918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5732414971529853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20892706761320723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43814529233985294, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8891497853511192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0405904251413154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.448685798049763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8564068673727288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12901176914653018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3668127318041488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8582966901792519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.682745717119526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5231338682896183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910901399684472, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8879528341612175, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2920346433003114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8446327502775328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9860106619671525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067048418246006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.936154037029425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7068993033357066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.242369013536334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13008724686134465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0405904251413154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39821354009943305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8564068673727288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3755151226033444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.252953835677753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6407662369192484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.682745717119526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2853384487837707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21666755632772383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06983355348630793, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2920346433003114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.692334945310588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3550058615256787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067048418246006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.936154037029425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7068993033357066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8678254268638134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28020345375515743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0928960970333241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2117901549683452, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.050315500859347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3755151226033444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.252953835677753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6407662369192484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.682745717119526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3603290787406862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21666755632772383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06983355348630793, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2920346433003114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.281018790535943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3550058615256787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6373321678643582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5732414971529853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20892706761320723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8678254268638134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8891497853511192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0405904251413154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.448685798049763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8564068673727288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12901176914653018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3668127318041488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8582966901792519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.682745717119526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5231338682896183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910901399684472, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8879528341612175, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2920346433003114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.281018790535943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3550058615256787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11677103575434244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.612432768949978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5719253282836587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8678254268638134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28020345375515743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0405904251413154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6640218589582589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8564068673727288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3755151226033444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.252953835677753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8397266097650897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.682745717119526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3458863164832542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7937366354496032, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21666755632772383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06983355348630793, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2920346433003114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8171887139586763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3550058615256787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6373321678643582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.381220664023739, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6841057268663409, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8678254268638134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8891497853511192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5474346761740914, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.448685798049763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7960069765332108, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12901176914653018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3668127318041488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48726738868664365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.682745717119526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3208280817587101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910901399684472, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8879528341612175, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2491100614571464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.281018790535943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3550058615256787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067048418246006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.936154037029425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7068993033357066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5770401701664052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28020345375515743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0405904251413154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.448685798049763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8564068673727288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3755151226033444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.252953835677753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8247805988690728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.682745717119526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2853384487837707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2195930579765436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06983355348630793, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8148417815236382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.078874112550788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.281018790535943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3550058615256787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5413657204999158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5732414971529853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20892706761320723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21840044002502168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8891497853511192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0405904251413154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33425882340721275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8564068673727288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12901176914653018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4951257382945828, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8582966901792519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0047534725518084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5231338682896183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6940026657692079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8879528341612175, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6302188897744385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0013961885177536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.281018790535943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3550058615256787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6373321678643582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5732414971529853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20892706761320723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8678254268638134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3445070766750289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39330233415600624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.448685798049763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8564068673727288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12901176914653018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3668127318041488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8582966901792519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.682745717119526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5231338682896183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910901399684472, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8879528341612175, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2920346433003114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4564938653468036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3550058615256787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067048418246006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.936154037029425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2763386631123494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.309407540775553, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28020345375515743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0405904251413154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.448685798049763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8564068673727288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0910711420335089, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.252953835677753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6407662369192484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.682745717119526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2853384487837707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21781003697984613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8879528341612175, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2920346433003114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2831201596828832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3550058615256787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6373321678643582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.013322881606885995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7068993033357066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8678254268638134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28020345375515743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0405904251413154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.448685798049763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8564068673727288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4903617396818172, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.25057070513738045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6407662369192484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.682745717119526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2853384487837707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21666755632772383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06983355348630793, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5837708781808058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1777506796976733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09070688419105638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6373321678643582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.436566228646684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08973950420192761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8678254268638134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43197456134540246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0405904251413154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39204899642569513, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8564068673727288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12901176914653018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0265072676023563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8582966901792519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.216121927204112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5893509781044441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5231338682896183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910901399684472, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8879528341612175, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20857777891800477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24145242124008928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14749680158499867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05773802220072355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0691902062132845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8190018482334742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5738609301995824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6133768744147167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.733858193928627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2551007574931468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.583806323785466, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4703887360766783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6525559590654404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4482718457929813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.074819192004751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4069602246111848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.248182782171112, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8202699623549334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2504451871617366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6515868566345175, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20009730725398345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24427024575595774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1512751840446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9911217437730049, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4641465791203725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4497197464272995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42673344442679007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.718752765689477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8653890744278236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3617844888879946, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42217113170556225, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45172840730235664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3881203196540033, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.074819192004751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6428382160184737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5349059595696708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6676669804448758, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.211627300858363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.746265783072551, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36944572292718125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7073176914546171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1741622418946904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.610646601487556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.613369145832412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5597922789602001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6461233426586237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4672212201039116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.144293590788655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7434901681995376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.443702615743756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2189394875573125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8894365253034988, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.27066047538419585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.25641129306874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.028378548261307, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.519619708220063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.295034812726236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3276070143321475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.659233269237884, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20009730725398345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5016143281992762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1512751840446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0691902062132845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3504307353566325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4497197464272995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6133768744147167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.733858193928627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8233961497076205, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3617844888879946, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8053831696078015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9094150576361713, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4482718457929813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.074819192004751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3184766390249344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.248182782171112, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8202699623549334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2504451871617366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.948000232772068, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49632431056179155, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9646429269898552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9617531868896827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05773802220072355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0691902062132845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8190018482334742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5738609301995824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2623444089913834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.265317966429795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2551007574931468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6045535137999474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4703887360766783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3111796679093345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.107295150905849, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.074819192004751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2192448856012064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.8029473476286775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8202699623549334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5133981598703686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.116564233589231, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20009730725398345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24427024575595774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1741622418946904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9502663253345923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9980592854002144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1739709049882823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4672212201039116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.718752765689477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7434901681995376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9777791693418927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42217113170556225, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5471576160318666, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4179928127609046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.25641129306874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.028378548261307, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1902876365265955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2325932923002862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1261769361297844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.061943410261252, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20857777891800477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24145242124008928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.019416547317793742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.613369145832412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.081946176170003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6461233426586237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6133768744147167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9737877102823314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7434901681995376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.583806323785466, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9572404428873145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25159836500938404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9502503501947981, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.6892960949044804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7206404663276685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.519619708220063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3621929483860106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2504451871617366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.061943410261252, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20857777891800477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24145242124008928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47863082816453795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05773802220072355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5107978292447473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4641465791203725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5738609301995824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6133768744147167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2080065459627827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1471501456314361, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8360452083475836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4703887360766783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37193265816298826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.107295150905849, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.2929267308102865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2192448856012064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.390903614313439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.240507273870425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2315657682499153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1403308372908665, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4918656822230706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5734470303381385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1512751840446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0691902062132845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4641465791203725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41634960603274523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42673344442679007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.718752765689477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2551007574931468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3617844888879946, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4703887360766783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6525559590654404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3881203196540033, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.810216896861401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4069602246111848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5349059595696708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8202699623549334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0912296861473132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6515868566345175, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20857777891800477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7073176914546171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1741622418946904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059686832425043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8522277214767027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6461233426586237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6133768744147167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2869640880802713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7434901681995376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8311889576140138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013286591179579674, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.48849524707508063, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4482718457929813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6186807594543557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3833008140172716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.248182782171112, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2242443087462382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3276070143321475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.061943410261252, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9396838564842472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7073176914546171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14749680158499867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05773802220072355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6158052771107252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3024989592182075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4449753918880809, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4672212201039116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1992564262359675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7434901681995376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.443702615743756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5453654168222117, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6525559590654404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4482718457929813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.25641129306874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.028378548261307, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.519619708220063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.295034812726236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3276070143321475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.834205251787402, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5503833617954492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7073176914546171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1741622418946904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.613369145832412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8522277214767027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6461233426586237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4672212201039116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0510382899732713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6145070952281331, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.452862769281322, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9572404428873145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5471576160318666, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6419468076673933, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.669435462449469, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.025827621685396526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5349059595696708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9398854005495161, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5492242326864725, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3867297020329437, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20857777891800477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24145242124008928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14749680158499867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9950316358063112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059686832425043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.027348184278458976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.677320205753227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6133768744147167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8178399262622935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1095230327360937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.583806323785466, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9445102435419591, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6525559590654404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4482718457929813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5387598584677273, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7206404663276685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9469884582023766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09611091354873813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2504451871617366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6515868566345175, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6369996428961529, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24427024575595774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.435800791503038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5439441075952154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1752063312721486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5986376534661455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6470279690900892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6393223335796061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8233961497076205, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8252537501248237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24245730860720058, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45172840730235664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3881203196540033, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.074819192004751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7014218476394525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5349059595696708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2324311396895302, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.211627300858363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.746265783072551, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10042271088223653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6907763376692875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.126395941667291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7205392793705916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41471099922926263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.652916606128434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5397112120540578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0620392618797452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0859822793257228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2692722922205297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7906712984561564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.864159105503607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10230615682481836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8375518420306953, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.802295623854376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7038089521953905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0544588347118003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5724499081818062, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30787280370133296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5350172977207248, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10042271088223653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6907763376692875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.126395941667291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7205392793705916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20959747047123725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.652916606128434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5397112120540578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0620392618797452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0859822793257228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2692722922205297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7906712984561564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.864159105503607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10230615682481836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8375518420306953, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.802295623854376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9665429495527758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49811963585635693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.286248815374428, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30787280370133296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5350172977207248, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17615240397614101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6907763376692875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0235399830961027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7205392793705916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41471099922926263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.652916606128434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5397112120540578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0620392618797452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2225141516414915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2692722922205297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7906712984561564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7239651572452463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10230615682481836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9884536730826834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8063831199627642, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7038089521953905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8438500992417428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46205634581448596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5478749582473816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5350172977207248, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10042271088223653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25941346201407833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.126395941667291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7205392793705916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41471099922926263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6480338646028045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0347094751559502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0115503452298311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0859822793257228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2692722922205297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7906712984561564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.864159105503607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10230615682481836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8375518420306953, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8626213388278179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7038089521953905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.010444622217732319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5724499081818062, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4180208521325337, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5569007059944697, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10042271088223653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6907763376692875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.126395941667291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7205392793705916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02706942885721869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.652916606128434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5397112120540578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.00999919553043327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2471759218662168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2692722922205297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7906712984561564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.864159105503607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10230615682481836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8375518420306953, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.802295623854376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7038089521953905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0544588347118003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5471531482685907, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6463662207276526, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5350172977207248, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10042271088223653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3051321919925827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1743023996476925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6601839920498647, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8584178992176148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.652916606128434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5985577139905476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5738872949180667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0859822793257228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2692722922205297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8817515027897243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7517363775022523, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0125434457219816, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8375518420306953, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8626213388278179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7038089521953905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.010444622217732319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7292654130227282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45851773963618925, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06251164613810112, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10042271088223653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8994859498369507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.634693017900475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7280186132681027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8584178992176148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6480338646028045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1117810189053046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0620392618797452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0859822793257228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8348878581392152, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8817515027897243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.873047079269635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10230615682481836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5898073955083738, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8626213388278179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7038089521953905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7015223905818877, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15151183118632183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0904918449036245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5569007059944697, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.526799325727459, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6085341828810051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0151384574061426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7205392793705916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41471099922926263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.652916606128434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5397112120540578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48690017601312885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2225141516414915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4345246117563947, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0729864402442213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.864159105503607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10230615682481836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8431826290797426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4963154989393304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7038089521953905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2009239596442341, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5724499081818062, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30787280370133296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5350172977207248, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5114868398608197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8493345027409858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.810351078915824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9502239283571228, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0975772170540594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.652916606128434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5985577139905476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.873816828233414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0859822793257228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2692722922205297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7906712984561564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.864159105503607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10230615682481836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9884536730826834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0608315795024439, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3438535319161435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.010444622217732319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15151183118632183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30787280370133296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23140448372347938, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10042271088223653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6907763376692875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0235399830961027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5314257670500635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8584178992176148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5093670823883873, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0620392618797452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2225141516414915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2692722922205297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5515005948126106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.864159105503607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10230615682481836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8375518420306953, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7493714138563634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7038089521953905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.010444622217732319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32680569892166367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09971482608517299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2921731010595184, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10042271088223653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0025244754689246474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.503515163636754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7205392793705916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41471099922926263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3889126328367065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5397112120540578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0620392618797452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2225141516414915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.051538105071072926, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7906712984561564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.864159105503607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10230615682481836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3614015867155347, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.802295623854376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8430908562708312, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7673504750738818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5724499081818062, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10193284323110044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5350172977207248, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09156203686922315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6907763376692875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9119941009307118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7205392793705916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8584178992176148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6480338646028045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5985577139905476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0620392618797452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1954381518321968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8348878581392152, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3538002598894634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.864159105503607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10230615682481836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9590806472415239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6490539126770467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7038089521953905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.010444622217732319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15151183118632183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30787280370133296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5350172977207248, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10042271088223653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6907763376692875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0235399830961027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7205392793705916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8584178992176148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6480338646028045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7162553843603197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0620392618797452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07154958857631932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1758246701298352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7636532998665111, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.864159105503607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6324493430551951, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6775351901931801, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8626213388278179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3876118214645488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.010444622217732319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15151183118632183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5775630417375216, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5569007059944697, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10042271088223653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6907763376692875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0235399830961027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.438834408081008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8065539800532517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.652916606128434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5397112120540578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6089355408803522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2225141516414915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2692722922205297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7906712984561564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8503092582037155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.572508592244884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9884536730826834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.802295623854376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.451573112646736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5137385062906685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1985869391347572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30787280370133296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5275590275431029, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10042271088223653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5993260132413762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6469978336284146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.284280839137191, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41471099922926263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.652916606128434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5537299031849782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0134152669659093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3363324186087755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2692722922205297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.134810014480758, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.017150308602887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31621214231132194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8375518420306953, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.802295623854376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7038089521953905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0544588347118003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5724499081818062, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.771948573277724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5350172977207248, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10042271088223653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6907763376692875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9119941009307118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9502239283571228, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41471099922926263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6743833369383927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5985577139905476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0620392618797452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0859822793257228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8348878581392152, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8817515027897243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2710877658474393, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10230615682481836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8375518420306953, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.103960931696465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8554430754219888, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5137385062906685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15151183118632183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1727205496996082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5569007059944697, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10042271088223653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6907763376692875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7581952929960534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7205392793705916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41471099922926263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.652916606128434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10923165562791781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0620392618797452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0859822793257228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18354364491249875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.47648041066518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.864159105503607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06578682575919906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.364150810626178, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.802295623854376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7038089521953905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.793132750340642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46349548566660115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30787280370133296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5169942219521891, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009185355164074815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22168534521283378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5536944260047234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.129697050782704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045063348891228094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6819267588739049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25070516752382027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9133006079128517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8516987944685865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.006776114241577869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3112296553338074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6287766665449968, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0151628586872767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.616397172010827, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7793496872848538, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.836220328832763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.463225169563071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2499770273708775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06737540015552743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7613734527367033, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009185355164074815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9282483709475878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8113046792873675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7376974450973077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045063348891228094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0909854393319354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11538484489814843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.634752448607059, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4637708098478042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12175965291011034, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3718258262176928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49780854967691546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0151628586872767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3554037561035507, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7731089052189459, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5788143058265223, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0639380795597737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4489437899459596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43988027011594877, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7613734527367033, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009185355164074815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22168534521283378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9846928249324791, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7376974450973077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16277201764928773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.166204168720884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08764818529259683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4144057200192477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17972821642781034, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18780438975598415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3718258262176928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19307357913674644, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.36098177410163496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03269108609975896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7731089052189459, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5788143058265223, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.299507051145121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6536626783973953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7027669967695476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7613734527367033, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009185355164074815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22168534521283378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8113046792873675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.886659564490261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045063348891228094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.166204168720884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08764818529259683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0074110749301748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5893333047050807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12175965291011034, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.933256379651227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49780854967691546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8385943917283845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03269108609975896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7731089052189459, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5788143058265223, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.463225169563071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6536626783973953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8818902196179116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7613734527367033, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7095536269270459, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22168534521283378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40255173477540934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.129697050782704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045063348891228094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.047803699300607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25070516752382027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9133006079128517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7976151659475128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.006776114241577869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3112296553338074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6287766665449968, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0151628586872767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.616397172010827, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7793496872848538, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.836220328832763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.463225169563071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2499770273708775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06737540015552743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7613734527367033, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38905421127725276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22168534521283378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9880984101658752, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.129697050782704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045063348891228094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6819267588739049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25070516752382027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9133006079128517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8516987944685865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.193502238567354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.30676408467247307, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6287766665449968, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0151628586872767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2802375617091612, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7793496872848538, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.836220328832763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.991856776784842, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2499770273708775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17140182205679955, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7613734527367033, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009185355164074815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9282483709475878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5536944260047234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7376974450973077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045063348891228094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.166204168720884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8588189801655243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9133006079128517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5719905178811193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.006776114241577869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3112296553338074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2408729168967665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0151628586872767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3554037561035507, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7731089052189459, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.836220328832763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.463225169563071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.49780851695564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43988027011594877, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7613734527367033, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5646846927402087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8774060099396395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2035593391808486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8595854705762174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045063348891228094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9310283989735773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08764818529259683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4144057200192477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5893333047050807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12175965291011034, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3718258262176928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49780854967691546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8385943917283845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03269108609975896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.613534340806657, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5788143058265223, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.463225169563071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14822927253759732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9963798414595543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7613734527367033, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009185355164074815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.726371410306352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8113046792873675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7376974450973077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045063348891228094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.166204168720884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.845644490596047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7666511655345967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5893333047050807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.006776114241577869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3718258262176928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6287766665449968, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8385943917283845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03269108609975896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7731089052189459, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5788143058265223, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.463225169563071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6536626783973953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9963798414595543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7613734527367033, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009185355164074815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22168534521283378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5536944260047234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0171310487487504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045063348891228094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6819267588739049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5539884629675076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4144057200192477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5893333047050807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.006776114241577869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.921928362604242, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49780854967691546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0151628586872767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03269108609975896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7731089052189459, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.306841428032603, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.463225169563071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.855268376538391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.059077765082932165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7613734527367033, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6243619818603772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.191973101590871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5536944260047234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.129697050782704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045063348891228094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8490839811775028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25070516752382027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9133006079128517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8516987944685865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4910627697815936, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3112296553338074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6287766665449968, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9250539522078604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9611510250365465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.891088764754225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.836220328832763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.426710800847453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2499770273708775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06737540015552743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7613734527367033, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009185355164074815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5023898003133891, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8113046792873675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7376974450973077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045063348891228094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.166204168720884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.845644490596047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4144057200192477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5893333047050807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5065432202933517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3718258262176928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49780854967691546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0151628586872767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3554037561035507, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7731089052189459, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.836220328832763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.463225169563071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.49780851695564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9963798414595543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3073972466656484, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009185355164074815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1725557748053832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5536944260047234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6446147360177503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045063348891228094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6819267588739049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25070516752382027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3670856366627888, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8516987944685865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.006776114241577869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3112296553338074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6287766665449968, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5998299984259592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.616397172010827, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7793496872848538, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.836220328832763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.463225169563071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2499770273708775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2954908246291251, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7613734527367033, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5586467132312631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13392322888296393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09134935988025791, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1328772005377603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2979883667173495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.468324919623495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0811904431326883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3503117514920165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1480948086446081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37120937428063394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6139020317936397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3339591045425564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3755151226033444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5096047337933736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33797651765620995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8438269838966814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0064640919309324, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0133079234749394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7257958050839299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9132685645023451, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.41880275897091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25419109727727013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.030903860279167417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8064495587803706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4470163994460326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2374606483509083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7646651097873476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07800063874319124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7878183772942653, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8249157632828991, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6139020317936397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3339591045425564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5388023606423904, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6703774987207389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7188931207925893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0957709777376508, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.23984387843656063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0133079234749394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0028468202114293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.877260703184789, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5586467132312631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13392322888296393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09134935988025791, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1328772005377603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2979883667173495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.468324919623495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.30575766905873986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07800063874319124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7483692661962151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06966098191190603, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6139020317936397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3339591045425564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5388023606423904, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5096047337933736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33797651765620995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3248426855134383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0064640919309324, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0133079234749394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8983959987807698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0017599618335939482, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5586467132312631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13392322888296393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09134935988025791, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2169854864049579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2979883667173495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.468324919623495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0811904431326883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3503117514920165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1480948086446081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1064482938565845, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6139020317936397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3339591045425564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19980208322565038, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5096047337933736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31957886229134275, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8438269838966814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0064640919309324, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0133079234749394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7257958050839299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9479742073366864, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5586467132312631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.170195660082684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47148697183762445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1328772005377603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2979883667173495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0983504288680006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0811904431326883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4668756264776066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1480948086446081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37120937428063394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6139020317936397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3339591045425564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9275453390342483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3812407945053624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21323292342952738, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8438269838966814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0064640919309324, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0133079234749394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7257958050839299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9132685645023451, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7884010791125833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21286719698033557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09134935988025791, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1328772005377603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4470163994460326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.468324919623495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0811904431326883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3503117514920165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1480948086446081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37120937428063394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6139020317936397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.25906591866997286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5388023606423904, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2995134938443096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7188931207925893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.953361923500523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6405698187812063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0133079234749394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7297927982945542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0017599618335939482, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7884010791125833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06573482530934507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3644348863863254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8064495587803706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4470163994460326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2374606483509083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7646651097873476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07800063874319124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.196142699730813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2928707246763902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6139020317936397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3339591045425564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5388023606423904, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2995134938443096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5368196882766192, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8438269838966814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6405698187812063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.019259991251801, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8983959987807698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0017599618335939482, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5586467132312631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13392322888296393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09134935988025791, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06761762184942244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4470163994460326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6528796161430794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0811904431326883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7797914292683685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1480948086446081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37120937428063394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6139020317936397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4782482926787689, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0012362986207195004, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16271816891343605, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7188931207925893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.023221768063267, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02066345915635215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.940486758447996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.146272577245535, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0017599618335939482, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20225592632316225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13392322888296393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.905371759343403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1328772005377603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4470163994460326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2374606483509083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0811904431326883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3503117514920165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.688668254862319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37120937428063394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6139020317936397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3339591045425564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5388023606423904, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2995134938443096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7188931207925893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6129846245377446, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6405698187812063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.521800412362002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8983959987807698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9112781315780312, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7884010791125833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13392322888296393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19174047911607656, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13331697025128364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2979883667173495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.185255994357437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0811904431326883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07800063874319124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1480948086446081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2928707246763902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6139020317936397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3339591045425564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3755151226033444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2995134938443096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33797651765620995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8438269838966814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6405698187812063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0133079234749394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8983959987807698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0017599618335939482, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5586467132312631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13392322888296393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09134935988025791, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1328772005377603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2979883667173495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3253815170368093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0811904431326883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3503117514920165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1480948086446081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37120937428063394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6139020317936397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3339591045425564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3755151226033444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5096047337933736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1837805410888633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8438269838966814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0064640919309324, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.39365900670908, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.035841341198135646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9132685645023451, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5586467132312631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13392322888296393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34553105359753633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5215091407836108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4470163994460326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2374606483509083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0811904431326883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5910493537258545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4465339375604076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2928707246763902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6139020317936397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3339591045425564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5388023606423904, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8174034130253022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7188931207925893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6602697060844553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0064640919309324, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0133079234749394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8983959987807698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0017599618335939482, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3268406883941871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9676878562385771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1512751840446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9648333555223416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5112045183073937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35052047730256797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5106977915537358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7792562295748913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40045211374482537, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3617844888879946, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33005168683480424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45172840730235664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9189078566645397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.577921911540935, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7559383771623317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3502568030478161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.362432646640962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5492242326864725, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9446539574471601, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20009730725398345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24538843340940458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1512751840446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28645236443496835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5112045183073937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24410580562699133, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42673344442679007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.718752765689477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8233961497076205, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3617844888879946, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33005168683480424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45172840730235664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3881203196540033, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9473641396081636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3869882423871017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3502568030478161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.362432646640962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5492242326864725, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9684721640711427, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20009730725398345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24538843340940458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1512751840446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9648333555223416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5112045183073937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4497197464272995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.027228960644793798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4335603784394906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8233961497076205, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3617844888879946, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33005168683480424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45172840730235664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3881203196540033, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.358921342637123, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.025827621685396526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3502568030478161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.362432646640962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5492242326864725, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9684721640711427, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.023748090431469082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.141082317546406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1512751840446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9648333555223416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5112045183073937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.045698744372632494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43897818273287137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.718752765689477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8233961497076205, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7925426755149259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8836545613834322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45172840730235664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3881203196540033, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.577921911540935, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.025827621685396526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9583586908149098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8516343432378102, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7568643515723867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9684721640711427, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20009730725398345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24538843340940458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1512751840446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7632250602696464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5112045183073937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2080070483444971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42673344442679007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.718752765689477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8233961497076205, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3617844888879946, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6324364729819374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45172840730235664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3881203196540033, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.577921911540935, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.025827621685396526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3502568030478161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.362432646640962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2133259772853533, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9684721640711427, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20009730725398345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2797808743461941, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.186535182977004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9648333555223416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5112045183073937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9362761291425737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4773917116898605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.718752765689477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.026574142389802713, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3617844888879946, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33005168683480424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45172840730235664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.644990900305666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.846540302652601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7893736109588466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3502568030478161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.362432646640962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5492242326864725, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9684721640711427, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20009730725398345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24538843340940458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1512751840446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9648333555223416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.2940631882714952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4497197464272995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8571791713579527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.718752765689477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8233961497076205, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3617844888879946, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5112792409260073, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45172840730235664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6927851733421515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.309665621787513, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.025827621685396526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7146184265573248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.362432646640962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6845519873234531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9684721640711427, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.819609471559402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7073176914546171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1741622418946904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.613369145832412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08555313678781895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6461233426586237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.686260373817303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4057586896916145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0981961254527568, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.443702615743756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9572404428873145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4625805144730464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10850643780611513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5711675699743455, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5847216808535372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.519619708220063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1657598867323102, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.575066747656934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.218181167357688, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5503833617954492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9692479066267888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8543734272545924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7037316587226417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.613369145832412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4235277464179474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9008767676600677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1066024400180616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3056415291808285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0981961254527568, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.443702615743756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9572404428873145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2938880146390404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4179928127609046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.890940175307535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.028378548261307, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.519619708220063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9310682088216106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.575066747656934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7956242008177643, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5503833617954492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7073176914546171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1741622418946904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.613369145832412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8522277214767027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6461233426586237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.686260373817303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4057586896916145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0981961254527568, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.443702615743756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6966476581101728, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4625805144730464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4179928127609046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5711675699743455, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08583766139376814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.9295265109007254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9310682088216106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.50280609368128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.777148039916542, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5503833617954492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7073176914546171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1741622418946904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3850532319634317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.613369145832412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2836951308850222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6461233426586237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1800002252652203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4308626075470343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0981961254527568, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.443702615743756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9572404428873145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0579231824179098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4179928127609046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5711675699743455, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.028378548261307, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.519619708220063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9310682088216106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.575066747656934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6476870275202034, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21400266816968944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7073176914546171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8417079013631223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4964699208430461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.613369145832412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1091660792099542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5066059031575998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.199163773272511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6583918731435707, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.300922010230084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41413025697094863, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9572404428873145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.800584382091405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4179928127609046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5711675699743455, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7395925864539958, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.519619708220063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9310682088216106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.575066747656934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7956242008177643, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2810650833232018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7073176914546171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1741622418946904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.613369145832412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8522277214767027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.012822543675113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.686260373817303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4057586896916145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8785903349442514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.443702615743756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7837090221060103, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4625805144730464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4179928127609046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5711675699743455, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1372997896661314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.519619708220063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9795685478908597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0453998210169724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0169589388172104, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5749166396805662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3143071217679245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1741622418946904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.613369145832412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.366885327223722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6461233426586237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.686260373817303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4057586896916145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7397526250616878, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885437755225718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8791889618470332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7050556996621163, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4179928127609046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5711675699743455, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.028378548261307, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.519619708220063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9310682088216106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.575066747656934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9810524181689635, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5503833617954492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8160708747876513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1741622418946904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2407161320218092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8522277214767027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6461233426586237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.686260373817303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4057586896916145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0981961254527568, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.443702615743756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9572404428873145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4625805144730464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4179928127609046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5711675699743455, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.39625088565200206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.519619708220063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9310682088216106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.575066747656934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7834575331074722, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5503833617954492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4453852236153845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4071874487956182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.613369145832412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8522277214767027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6461233426586237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.686260373817303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4057586896916145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0981961254527568, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.443702615743756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9572404428873145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4625805144730464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1887466152118429, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5711675699743455, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7883163990051754, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.519619708220063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9310682088216106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.575066747656934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1255126312276214, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0029468983894632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3874109494654483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1512751840446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5497037855559292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21578838110347953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6605845465580353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0060467906631143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5169699948063345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.318523951155384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8198532065775082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.700612024346373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39111569973817095, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.71567402254901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1490326183561335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.074819192004751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9291992795789534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.8029473476286775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8808333990557462, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2941139539203166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.827309453208481, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5099999987192929, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3874109494654483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1512751840446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9383690279254525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1217529015533126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6605845465580353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5773434676843269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9770962126592448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.318523951155384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48957616087892525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8891473902875024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8773828432067257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2670176147866519, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9409435153047587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.074819192004751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9120761182194057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.7624173744995457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9711198069310508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2941139539203166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1013129926175815, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0029468983894632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3874109494654483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1512751840446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8659422646049821, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21578838110347953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.522198532944319, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3084789978530048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7716465305221669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.318523951155384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8198532065775082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.700612024346373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39111569973817095, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7381640119917636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9409435153047587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.074819192004751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0059135707754003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.8029473476286775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7305543879791985, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1413823140972317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.534198620798051, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0029468983894632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7575247209024005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.602811501403495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8659422646049821, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3410749137045277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6605845465580353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6550468127316449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5431214443169552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4842961655214282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8198532065775082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.700612024346373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39111569973817095, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7381640119917636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2095874942656493, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5231007448449745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.785980122326482, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.8029473476286775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7305543879791985, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2941139539203166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5774705769298745, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0029468983894632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3874109494654483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1512751840446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8659422646049821, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21578838110347953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6605845465580353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.257036569193358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7716465305221669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.318523951155384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8198532065775082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.700612024346373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39111569973817095, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7381640119917636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9409435153047587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5738062634267997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2610260868677483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.910508371375175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6612477040145217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2941139539203166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0191418694017313, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0029468983894632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3874109494654483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1512751840446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8659422646049821, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7021737172785963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6605845465580353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3542685322240606, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7716465305221669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.318523951155384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8198532065775082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.700612024346373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39111569973817095, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7381640119917636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9409435153047587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.074819192004751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.435315771887313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.8029473476286775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7305543879791985, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2941139539203166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.746265783072551, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0029468983894632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3874109494654483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1512751840446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8659422646049821, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21578838110347953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6605845465580353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5773434676843269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7716465305221669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8854850423919318, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8198532065775082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.983561321352882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39111569973817095, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7381640119917636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9409435153047587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1615020942249434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7311311285827204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.8029473476286775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7305543879791985, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2941139539203166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.746265783072551, enabled: true}
species:
  - id: 1
    best_fitness: 1.6898265817498626
    last_improved: 2
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020]
    representative:
      id: 9903
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.506584068325424, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.43707434418163055, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.281018790535943, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3550058615256787, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9067048418246006, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.8249076958430575, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6104242326147087, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5793514434393265, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.0905292172271347, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6994069069561508, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.448685798049763, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.31359651665976074, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.12901176914653018, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.252953835677753, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7994833101723169, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.8741675673650335, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7833259683740276, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.717441537501754, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.054699110069094586, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.21602524433102765, enabled: true}
  - id: 126
    best_fitness: 1.6898265817498626
    last_improved: 86
    created: 82
    members: [10025, 10028, 10029, 10034, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9995
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3869082557149589, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.21104618575268175, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.1512751840446, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2987103527151935, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.21578838110347953, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.4641465791203725, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.677320205753227, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7716465305221669, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.5941367041815337, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8233961497076205, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.8360452083475836, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.10619893762214191, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3111796679093345, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.107295150905849, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.074819192004751, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.2192448856012064, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.8029473476286775, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7305543879791985, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.2315657682499153, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.746265783072551, enabled: true}
  - id: 129
    best_fitness: 1.6898265817498626
    last_improved: 86
    created: 86
    members: [10035, 10036, 10038, 10039, 10040, 10042, 10043, 10044, 10045, 10046, 10048, 10049, 10051]
    representative:
      id: 9937
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.23738974100889793, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.16728279948977642, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.126395941667291, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8792829018394904, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9245197119179398, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.652916606128434, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8946061228015642, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.681623837597273, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3184610131934058, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2692722922205297, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.794137380642896, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.873047079269635, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.10230615682481836, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.7791481346751243, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.8626213388278179, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6397259827174306, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.07506223956065047, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.38913920597645146, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.27212097803525775, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.13386782665858432, enabled: true}
  - id: 140
    best_fitness: 1.6898265817498626
    last_improved: 97
    created: 93
    members: [10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064]
    representative:
      id: 9948
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.009185355164074815, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.22168534521283378, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5536944260047234, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.8074344497285268, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.045063348891228094, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.6819267588739049, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9855503942244697, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9133006079128517, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3102852003561143, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.006776114241577869, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.26056628794243153, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6287766665449968, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.0151628586872767, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.616397172010827, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6962390562399807, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.836220328832763, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.463225169563071, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.2499770273708775, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.06737540015552743, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2948364803387378, enabled: true}
  - id: 141
    best_fitness: 1.6898265817498626
    last_improved: 99
    created: 94
    members: [10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076]
    representative:
      id: 9963
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.833519046409297, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.647060036793391, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5425633180165423, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1328772005377603, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6501538725077723, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7481915791837872, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7646651097873476, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4813411699646728, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0812998333084347, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2928707246763902, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.710902697719462, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.1900028563808766, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5388023606423904, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.100151776951257, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.6732604868247833, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.1172584659042113, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6405698187812063, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0853345407267732, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8983959987807698, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.0017599618335939482, enabled: true}
  - id: 144
    best_fitness: 1.6898265817498626
    last_improved: 97
    created: 97
    members: [10022, 10077, 10078, 10079, 10080, 10081, 10082, 10083]
    representative:
      id: 9978
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.20009730725398345, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.04174347621113367, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.1512751840446, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9648333555223416, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.1752063312721486, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.07318082808502802, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.42673344442679007, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.718752765689477, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9662970345425185, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3617844888879946, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3839830573879883, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.45172840730235664, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5889421662229688, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.110728340817362, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6428382160184737, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.2200279898170796, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.362432646640962, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.5492242326864725, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.746265783072551, enabled: true}
  - id: 145
    best_fitness: 0.4907637287601
    last_improved: 98
    created: 97
    members: [10023, 10026, 10027, 10030, 10032, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092]
    representative:
      id: 9986
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5503833617954492, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7073176914546171, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.1741622418946904, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6062373196453752, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.613369145832412, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8522277214767027, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.6461233426586237, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.686260373817303, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.4057586896916145, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0981961254527568, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.443702615743756, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.9572404428873145, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.4625805144730464, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.4179928127609046, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.5711675699743455, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.028378548261307, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.519619708220063, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9310682088216106, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.575066747656934, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.7956242008177643, enabled: true}
  - id: 148
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10021, 10024, 10031, 10033]
    representative:
      id: 10021
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.20857777891800477, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.24145242124008928, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.14749680158499867, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.05773802220072355, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0691902062132845, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8190018482334742, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5738609301995824, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6133768744147167, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.733858193928627, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2551007574931468, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.583806323785466, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4703887360766783, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6525559590654404, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4482718457929813, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.074819192004751, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4069602246111848, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 4.248182782171112, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8202699623549334, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.2504451871617366, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.6515868566345175, enabled: true}
  - id: 149
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10037]
    representative:
      id: 10037
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.17615240397614101, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6907763376692875, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.0235399830961027, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7205392793705916, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.41471099922926263, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.652916606128434, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5397112120540578, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0620392618797452, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2225141516414915, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2692722922205297, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.7906712984561564, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7239651572452463, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.10230615682481836, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.9884536730826834, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.8063831199627642, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.7038089521953905, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8438500992417428, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.46205634581448596, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.5478749582473816, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5350172977207248, enabled: true}
  - id: 150
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10041, 10047, 10050]
    representative:
      id: 10041
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.10042271088223653, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8994859498369507, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.634693017900475, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7280186132681027, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8584178992176148, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6480338646028045, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.1117810189053046, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0620392618797452, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0859822793257228, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8348878581392152, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8817515027897243, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.873047079269635, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.10230615682481836, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.5898073955083738, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.8626213388278179, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.7038089521953905, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7015223905818877, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.15151183118632183, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0904918449036245, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.5569007059944697, enabled: true}
champion:
  fitness: 1.6898265817498626
  generation: 2
  genome:
    id: 244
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1897815491386834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.575035413865312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47789050249208853, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.299426713720096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7587697485483964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3025174800189496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5272796675863877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12836711552727564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36413476461501104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14902385245505445, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.952010198992142, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06166158576077222, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.655133025123126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6886916856149681, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6439253290696885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8612577686378644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5396479044478351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.690174165551168, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.552506947924571, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9740277987992247, enabled: true}
history:
  - [0, 0.6621425876035927, 0.032048157434047805, 0.12851325777734737, 0, 41, 3, 6, 20, 0]
  - [1, 0.6621425876035927, 0.06740288558517325, 0.1766504208322687, 0, 100, 7, 6, 20, 0]
  - [2, 1.6898265817498626, 0.3039610438765641, 0.2765573845698102, 0, 244, 7, 6, 20.01, 0.01]
  - [3, 1.6898265817498626, 0.48463375751843346, 0.4336330195813945, 0, 313, 4, 6, 20, 0]
  - [4, 1.6898265817498626, 0.5059401217774804, 0.5166406042373114, 0, 406, 7, 6, 20, 0]
  - [5, 1.6898265817498626, 0.5673004316403099, 0.5572315039387871, 0, 500, 4, 6, 20, 0]
  - [6, 1.6898265817498626, 0.6142848723608363, 0.5729822614608988, 0, 600, 4, 6, 20, 0]
  - [7, 1.6898265817498626, 0.5580353455521698, 0.5804728790031406, 0, 700, 5, 6, 20, 0]
  - [8, 1.6898265817498626, 0.6159302791257112, 0.5763553424792096, 0, 800, 7, 6, 20.01, 0.01]
  - [9, 1.6898265817498626, 0.7481326942100165, 0.6364074572783747, 0, 900, 7, 6, 20, 0]
  - [10, 1.6898265817498626, 0.8254476834033357, 0.6654038031771551, 0, 1000, 7, 6, 20, 0]
  - [11, 1.6898265817498626, 0.8121153755684776, 0.6357230004897602, 0, 1100, 7, 6, 20, 0]
  - [12, 1.6898265817498626, 0.6171208355138174, 0.516644919627898, 0, 1200, 7, 6, 20, 0]
  - [13, 1.6898265817498626, 0.6127980997186614, 0.5684760837576366, 0, 1300, 8, 6, 20, 0]
  - [14, 1.6898265817498626, 0.6398732228422067, 0.6229431859427186, 0, 1400, 9, 6, 20, 0]
  - [15, 1.6898265817498626, 0.8106441460468704, 0.6482428974784233, 0, 1500, 11, 6, 20, 0]
  - [16, 1.6898265817498626, 0.7882380100948477, 0.6433628197348364, 0, 1604, 10, 6, 20, 0]
  - [17, 1.6898265817498626, 0.7269948864890479, 0.5826188762610319, 0, 1700, 10, 6, 20, 0]
  - [18, 1.6898265817498626, 0.6839412235805438, 0.5575944927024591, 0, 1807, 7, 6, 20, 0]
  - [19, 1.6898265817498626, 0.8312044749767484, 0.646309104230224, 0, 1908, 8, 6, 20, 0]
  - [20, 1.6898265817498626, 0.8500962761972148, 0.6536398388049831, 0, 2000, 8, 6, 20, 0]
  - [21, 1.6898265817498626, 0.8375406759716246, 0.6548784144583605, 0, 2100, 9, 6, 20.01, 0.01]
  - [22, 1.6898265817498626, 0.9136302441235437, 0.6556172200323032, 0, 2200, 8, 6, 20, 0]
  - [23, 1.6898265817498626, 0.6851568030351969, 0.6377269189571109, 0, 2300, 9, 6, 20, 0]
  - [24, 1.6898265817498626, 0.8266989663355446, 0.6179726690982593, 0, 2400, 8, 6, 20, 0]
  - [25, 1.6898265817498626, 0.765120420523553, 0.6660572057500141, 0, 2500, 8, 6, 20, 0]
  - [26, 1.6898265817498626, 0.8387125827322853, 0.6424664624038735, 0, 2600, 8, 6, 20, 0]
  - [27, 1.6898265817498626, 0.7976574095014074, 0.6168660395142017, 0, 2700, 9, 6, 20, 0]
  - [28, 1.6898265817498626, 0.7302037508208984, 0.6122165302334764, 0, 2800, 6, 6, 20, 0]
  - [29, 1.6898265817498626, 0.8205449215235481, 0.6169442714320393, 0, 2900, 3, 6, 20, 0]
  - [30, 1.6898265817498626, 0.6678567666239875, 0.5791047334791185, 0, 3000, 3, 6, 20, 0]
  - [31, 1.6898265817498626, 0.8117495279241345, 0.6251830456421316, 0, 3100, 5, 6, 20, 0]
  - [32, 1.6898265817498626, 0.655067704976979, 0.5865380541170331, 0, 3200, 4, 6, 20, 0]
  - [33, 1.6898265817498626, 0.7488337877660491, 0.5675748299036657, 0, 3300, 6, 6, 20, 0]
  - [34, 1.6898265817498626, 0.6276406977686172, 0.5250579132944301, 0, 3400, 8, 6, 20, 0]
  - [35, 1.6898265817498626, 0.7003148743572987, 0.6424432628404633, 0, 3500, 7, 6, 20, 0]
  - [36, 1.6898265817498626, 0.8181520260667992, 0.6028710030020696, 0, 3600, 6, 6, 20, 0]
  - [37, 1.6898265817498626, 0.6613957467260622, 0.5217223730778058, 0, 3700, 9, 6, 20, 0]
  - [38, 1.6898265817498626, 0.7504040114373498, 0.6239129173084746, 0, 3800, 9, 6, 20, 0]
  - [39, 1.6898265817498626, 0.5722790090372972, 0.5375983149276293, 0, 3900, 10, 6, 20, 0]
  - [40, 1.6898265817498626, 0.6938945016643027, 0.5968128552538299, 0, 4000, 8, 6, 20, 0]
  - [41, 1.6898265817498626, 0.7169820678779524, 0.6354052486768337, 0, 4100, 7, 6, 20, 0]
  - [42, 1.6898265817498626, 0.6994658087416855, 0.5827681280579895, 0, 4200, 9, 6, 20, 0]
  - [43, 1.6898265817498626, 0.6619081377957482, 0.6284977273715059, 0, 4300, 10, 6, 20, 0]
  - [44, 1.6898265817498626, 0.6996789015489874, 0.6057243511245358, 0, 4400, 10, 6, 20, 0]
  - [45, 1.6898265817498626, 0.8057349087998678, 0.6421359757148689, 0, 4500, 8, 6, 20, 0]
  - [46, 1.6898265817498626, 0.7163637427684563, 0.6476945858769099, 0, 4600, 8, 6, 20.01, 0.01]
  - [47, 1.6898265817498626, 0.6902468640534204, 0.6361882887957668, 0, 4700, 9, 6, 20, 0]
  - [48, 1.6898265817498626, 0.7053160412190294, 0.59523620889054, 0, 4800, 9, 6, 20, 0]
  - [49, 1.6898265817498626, 0.734607389998261, 0.6427251686257058, 0, 4900, 10, 6, 20, 0]
  - [50, 1.6898265817498626, 0.7424377306116361, 0.6053585621174672, 0, 5000, 10, 6, 20, 0]
  - [51, 1.6898265817498626, 0.836028542355061, 0.614607205631266, 0, 5100, 6, 6, 20, 0]
  - [52, 1.6898265817498626, 0.8143663017910537, 0.6370157750437457, 0, 5200, 12, 6, 20, 0]
  - [53, 1.6898265817498626, 0.6943599922440227, 0.5588487131233421, 0, 5300, 11, 6, 20, 0]
  - [54, 1.6898265817498626, 0.7414377255883189, 0.6076847286093604, 0, 5400, 9, 6, 20, 0]
  - [55, 1.6898265817498626, 0.7691541193411835, 0.6258029170106443, 0, 5500, 11, 6, 20, 0]
  - [56, 1.6898265817498626, 0.8647102993396952, 0.6426515491696017, 0, 5600, 11, 6, 20, 0]
  - [57, 1.6898265817498626, 0.8369851048215579, 0.6385190691220854, 0, 5700, 15, 6, 20.01, 0.01]
  - [58, 1.6898265817498626, 0.9646240613249987, 0.641623026452086, 0, 5800, 13, 6, 20, 0]
  - [59, 1.6898265817498626, 0.8207355107385388, 0.6754078821753225, 0, 5901, 13, 6, 20, 0]
  - [60, 1.6898265817498626, 0.7643553632038942, 0.6314091280993469, 0, 6000, 11, 6, 20, 0]
  - [61, 1.6898265817498626, 0.7838793937572837, 0.640827230393523, 0, 6100, 11, 6, 20, 0]
  - [62, 1.6898265817498626, 0.8810330196871284, 0.6468652080122615, 0, 6200, 11, 6, 20, 0]
  - [63, 1.6898265817498626, 0.8234937289305, 0.6723289439193361, 0, 6300, 13, 6, 20, 0]
  - [64, 1.6898265817498626, 0.8591836926847022, 0.6441125402483516, 0, 6400, 11, 6, 20, 0]
  - [65, 1.6898265817498626, 0.6595360190194904, 0.6066289020924344, 0, 6500, 10, 6, 20, 0]
  - [66, 1.6898265817498626, 0.6698726789386313, 0.5410686731200828, 0, 6600, 8, 6, 20, 0]
  - [67, 1.6898265817498626, 0.6689158625203098, 0.642400733234869, 0, 6700, 8, 6, 20, 0]
  - [68, 1.6898265817498626, 0.8144293579981029, 0.660917207133902, 0, 6800, 8, 6, 20, 0]
  - [69, 1.6898265817498626, 0.7702010935019189, 0.6217507148713851, 0, 6900, 10, 6, 20, 0]
  - [70, 1.6898265817498626, 0.711361181351773, 0.6241661749166079, 0, 7000, 8, 6, 20, 0]
  - [71, 1.6898265817498626, 0.7113404459510148, 0.6500042022600119, 0, 7100, 10, 6, 20, 0]
  - [72, 1.6898265817498626, 0.6732735126714239, 0.6311076999327926, 0, 7200, 8, 6, 20, 0]
  - [73, 1.6898265817498626, 0.7390481479935745, 0.6098234368926886, 0, 7300, 8, 6, 20, 0]
  - [74, 1.6898265817498626, 0.7807576934984302, 0.6086403868761565, 0, 7400, 7, 6, 20, 0]
  - [75, 1.6898265817498626, 0.6994579124212634, 0.5794382232235988, 0, 7500, 7, 6, 20, 0]
  - [76, 1.6898265817498626, 0.6218697455959429, 0.5435507943257039, 0, 7600, 5, 6, 20, 0]
  - [77, 1.6898265817498626, 0.704151026946306, 0.5664543526498581, 0, 7700, 7, 6, 20, 0]
  - [78, 1.6898265817498626, 0.6879809365618906, 0.5837733169261672, 0, 7800, 8, 6, 20, 0]
  - [79, 1.6898265817498626, 0.6217139475733479, 0.5356259537139378, 0, 7900, 6, 6, 20, 0]
  - [80, 1.6898265817498626, 0.5858863298110988, 0.5209437322890418, 0, 8000, 9, 6, 20, 0]
  - [81, 1.6898265817498626, 0.6135235543147239, 0.5462545267875971, 0, 8100, 8, 6, 20, 0]
  - [82, 1.6898265817498626, 0.776549422228573, 0.5786433852964945, 0, 8200, 10, 6, 20, 0]
  - [83, 1.6898265817498626, 0.7103573992295326, 0.5681646035812683, 0, 8300, 10, 6, 20, 0]
  - [84, 1.6898265817498626, 0.6770963579222243, 0.5835402099067742, 0, 8400, 10, 6, 20, 0]
  - [85, 1.6898265817498626, 0.7126558967052956, 0.5946682887115348, 0, 8500, 9, 6, 20, 0]
  - [86, 1.6898265817498626, 0.7764355520322167, 0.6658096664509897, 0, 8600, 11, 6, 20, 0]
  - [87, 1.6898265817498626, 0.7137144459256861, 0.5732542091451965, 0, 8700, 13, 6, 20, 0]
  - [88, 1.6898265817498626, 0.6244446973803108, 0.493320738227375, 0, 8800, 12, 6, 20, 0]
  - [89, 1.6898265817498626, 0.7686417041663465, 0.6459687410736681, 0, 8900, 13, 6, 20, 0]
  - [90, 1.6898265817498626, 0.761733659794037, 0.6097712494285771, 0, 9000, 11, 6, 20, 0]
  - [91, 1.6898265817498626, 0.8405995774609332, 0.6152496862571918, 0, 9100, 8, 6, 20, 0]
  - [92, 1.6898265817498626, 0.8719652550125674, 0.6538748893431373, 0, 9200, 8, 6, 20, 0]
  - [93, 1.6898265817498626, 0.7008614626982179, 0.6170256235485252, 0, 9300, 11, 6, 20, 0]
  - [94, 1.6898265817498626, 0.7385408234187163, 0.5900382416653746, 0, 9400, 12, 6, 20, 0]
  - [95, 1.6898265817498626, 0.7132503250610334, 0.6049149937369477, 0, 9500, 11, 6, 20, 0]
  - [96, 1.6898265817498626, 0.7168914364587529, 0.5620284647883648, 0, 9600, 11, 6, 20, 0]
  - [97, 1.6898265817498626, 0.6697928300104284, 0.5043905886814295, 0, 9700, 11, 6, 20, 0]
  - [98, 1.6898265817498626, 0.6620307736299048, 0.5794328665019497, 0, 9800, 9, 6, 20, 0]
  - [99, 1.6898265817498626, 0.6923553008032003, 0.5839758800577717, 0, 9900, 9, 6, 20, 0]
# checksum 1cbf34d7bcfc0731
