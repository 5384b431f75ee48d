taugait_checkpoint: 1
generation: 39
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

rng: 3069472234651841737 380023995025224879 10947079287679036128 8421982514900580491 16140711993876851841 4083990759529332760 12935157780878876812 2454761993828695657 13156200349650659392 12126517160150641878 9192442125579946462 13197117188271825495 5126519322996857404 4622509373870011147 7804193627842404882 6137722232647429297 49688204419033949 3083846565505151858 10338365741261901980 8840735202814875016 11219263163905250759 9937799970821894099 14567079004524585324 13007860861041881457 2397626612846550698 17367642275499408542 17997301558645009395 14491464879076652115 5459591530931148571 1895067386198025402 4742898519833666061 3582289157282512819 483056400012729795 5241367042313978911 8531356879862810280 12950755373320847714 1869319666276249782 6292215330728708940 6150458524204911781 5988778743413022661 5706945558809873430 14390304917536248444 3094659258776899458 14415150510539876026 284069412583674535 12949770001041882300 10401087948757678162 17694254615483855405 9388187605269778280 5249158281141336391 5467437817233157693 10464091333141008709 17639884907188344828 10513946095251167048 3862945513615917686 13790858710963464959 7730691860475115255 8874951320296205869 15647035306850513194 17867887688088669706 12167546511479828234 12273876791912387469 4223328265920079109 10370133655453252607 11693037990616372617 13981401518644171034 1825064979160931454 14667984779374355205 12741516919137744993 3911174959443076070 7596975758332979253 17408990708331331103 12056200321526105316 6045447090423355515 6726853493847317827 423040526866784571 10135855360415367284 3662341797074192734 1992802698106444350 6124654385886341116 8990911868294692263 11241293573036478414 17234664831664396770 8734099511127837547 2447000629639719035 16822965299611106799 6040540992853981308 3761311944442736324 9754625318328753198 18398748009780213563 17033743038117123156 8133721194473377597 7999540329821271159 5165005536465873342 477881680541177075 11318846985463480771 975184296262270485 6631132292399156750 12500205296754652297 1991524299264790207 1945438133168710901 11398216895105646041 8219649285769416753 17012143723561313935 13476763608728832940 13577883529509582863 9011448004260261031 2216265512910231745 10373840280157970428 15336492388165404209 4434785411539647548 34815912454043822 1404707943169981028 7321061831193380650 6525356683759998809 14845678406226297479 15899414852952761053 2935604509486136382 1292969301991289235 14155110717852622999 8836934787622656457 18276330961655678724 13599620492106803333 1924833169690637192 11290981409443426985 11183175539239262818 10626783354364786142 2318852544269812857 6445241657688309362 13695398732300415766 8975002061888659231 10842861776727546323 8152433222478798149 8887315727661444565 16634000327507840532 4953126661989367310 6752215272277427615 5363160129714618267 17589296186099883936 3353118090206313736 10556816334046381480 2782143510518455356 319623015393658472 17579711022917266764 1429368482285730524 13229684445918191303 6266252587728737331 17143313806297300347 4386777940281723825 3148901558157939966 10907697260996649724 18098778226138682426 9380216484997835452 2177737704626457686 4678338523985310502 9424579766019604799 13835293809389002776 11923550169588436456 13102655380112640318 2642686774944210225 14658027812027850459 14054833515626461882 10868813709259419246 12966774393472162017 10562004166375424230 9922489928975016067 16857187587048043672 7959410005036942957 1104313580127966854 10094792379790490902 11275235039665535712 3548685831618901166 11433440325966490401 3544389227501294749 1659154466274181996 18257865897936837261 2448810946304774227 675236801769250515 4838415280428021766 16103902259254366388 18267909764212760895 3470485266282515411 15487206630668828370 14951752180580160441 3093498106582420385 1816271070857811792 7427115672063813767 6160451519760715212 2049431774255254759 15618424367152371818 12750886826916216341 8309953994285523697 1372530364610639610 4645991245364328531 13087903024904341625 17268025307971013139 10572480509870765601 4317918218693815356 1155445665842420824 13295762650052832711 11738962821027599632 10932320825982014527 1694571772735041324 12363759955777539137 5583552807065780084 232159441556371218 2646794766564508828 8189765745498444673 8953592959171719421 2486214738989438954 4082951493402605680 10985344321255199909 17187047762585628395 14583205024431547199 7188256706110217713 17242422986301326331 16644824630354281350 14881796356145533929 5257117393763665219 12798431079092766136 1227811937314309131 927993552060828461 5956609787979966198 830579989401104402 15376010366258723999 17445384839478411801 13888985053189095019 11639667748579698436 1150846537433173016 6766725675214978626 8270911273986471784 9003911556379819425 13681446520508643631 11283294134596259722 4104802341315786255 15422114407130551358 511286897591928709 424475020779755788 5504888415824131283 7032342363389707045 16034025275011788511 12820517277502607113 10729247245580638567 14922367777786447044 17731594919769281228 4676022080849301739 2417302729959751473 9870653349940345540 6728057665940002974 3195909937007544264 8667300075385266369 7832946605769139906 6144740119928755749 8554401701330324238 1928860537495149438 15367452742914372883 12403161185547945522 7311833151832124313 12806891337526973530 15249899384337745508 4947007934072135122 13643150189602663328 14009806388599126417 7784088812553475488 523541818393537519 16600702854778173478 26025411883129955 4122933171219269474 1669512380884912682 11418150650849647608 4199801309957316945 9936146359955740006 10285548653638557027 5492326552830209274 7605882487047741485 13642434843728060775 12053503709291079041 1100923271178073110 1678906458404751645 13955171902291162406 2166628764929012088 340344936613125559 3796630824025808725 6060276979804379573 3228973534433193922 17229438211250909944 12294952683539795686 14784875632269923080 11038514026075120558 10897309477491085519 395934217471296679 3311914053653593410 2839237090302657683 13401542275830615470 1848958475618453982 2639830549906760181 9109751694467654277 1609432229089792359 4064246978394835711 10682776859540336533 802794611767630508 5788139650999507021 17265065314427003490 1339874618822795730 18210690737687693164 4509279392163824688 1874074337946656896 15028504282245504407 14609256911949761006 13946153096619496954 17789321788904545902 3008444555325645490 244
next_genome_id: 4000
next_species_id: 52
threshold: 6
innovations:
  next_node: 11
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 5, 21], [10, 5, 23]]
  splits: [[0, 5, 10], [1, 5, 9]]
genomes:
  - id: 3900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1097547669157013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4228271169236981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2655433586822804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7845241518161044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6959284376529715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44946619902546003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3321614117262515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36626888199786956, enabled: true}
  - id: 3901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6885511411364758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.636849233690884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7704313216462716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.203918459733194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.180303725790836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9342061830023668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.283408614102174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5223105880728778, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7300441203073673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9366902663043857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36626888199786956, enabled: true}
  - id: 3902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6885511411364758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1097547669157013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7365958170368327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7704313216462716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2225920940787356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0500473720364543, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11930137982340278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.071289896836941, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.283408614102174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3244432413332034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09394688677833463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36626888199786956, enabled: true}
  - id: 3903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6885511411364758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1097547669157013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3577149711823371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8326062890672221, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5006273526560703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.246487888367797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2655433586822804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7845241518161044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5714749744258496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6959284376529715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4735563799439084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24478201214673737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6443635192343835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27756953783321237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36626888199786956, enabled: true}
  - id: 3904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6885511411364758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1097547669157013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.253976755224929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.68672993557588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7704313216462716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.203918459733194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.180303725790836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5166649189751329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4353210564895744, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.27823871671415323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6959284376529715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.283408614102174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44946619902546003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3321614117262515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6218483715624091, enabled: true}
  - id: 3905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6125744795934787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1097547669157013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6902868152593833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6674942890306401, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7704313216462716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.203918459733194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2501355674725927, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5463218330941197, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2812963138630393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8735145359342283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.283408614102174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44946619902546003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9951629343113269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04305317841805112, enabled: true}
  - id: 3906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.719262481650782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1097547669157013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.925602313661608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13238101842003647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39223802176167677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2655433586822804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7845241518161044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.583472687115714, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0405001571024162, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.27823871671415323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6959284376529715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1936328467837702, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.325996523488254, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23266290440150916, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36346847057694087, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6218483715624091, enabled: true}
  - id: 3907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3694695413051545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1097547669157013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.253976755224929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.207116885295641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6612926541977693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7845241518161044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5889631329687331, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4629757753123904, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6959284376529715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34624413943783616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1661113108803312, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23266290440150916, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.382259940741616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6218483715624091, enabled: true}
  - id: 3908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5573040693489096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15598052066450796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.62091914385362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4228271169236981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2655433586822804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7845241518161044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6959284376529715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1231221074183426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44946619902546003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1984269810591828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36626888199786956, enabled: true}
  - id: 3909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6885511411364758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1097547669157013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4138762348762346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1067998312208627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7704313216462716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.203918459733194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.180303725790836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.059849105411633574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6959284376529715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.283408614102174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44946619902546003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3321614117262515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10802629312006157, enabled: true}
  - id: 3910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6885511411364758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1097547669157013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5482246774887023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6612926541977693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9301454106980293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8805015421177459, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6959284376529715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7559663196924715, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.325996523488254, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23266290440150916, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6218483715624091, enabled: true}
  - id: 3911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6885511411364758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8377857588516335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9905759566334706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9512718981505071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7387003345331047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7792232761756845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.180303725790836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23840041379435659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0016975325620536275, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.283408614102174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44946619902546003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3321614117262515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7531600194673465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.28932701561402163, enabled: true}
  - id: 3912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6885511411364758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1097547669157013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.112979896799625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.253976755224929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8399830882846488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.203918459733194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7845241518161044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8805015421177459, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6959284376529715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9201292772313803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.325996523488254, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3321614117262515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6218483715624091, enabled: true}
  - id: 3913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.238288345310999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1097547669157013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.290665567030237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4228271169236981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6612926541977693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21224167312196252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4368260532678478, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.27823871671415323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6959284376529715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.325996523488254, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14974023747583787, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.382259940741616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1388308752798548, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36626888199786956, enabled: true}
  - id: 3914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2852211441401187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0274012698592496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7704313216462716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.203918459733194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7592536689300255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5058012275162089, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.283408614102174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44946619902546003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3321614117262515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4091181847313638, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36626888199786956, enabled: true}
  - id: 3915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2809959021301044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6251673175373632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5295862665344258, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.703614183184152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.615330902472904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5280411248314976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5600800558316053, enabled: true}
  - id: 3916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2679682281275366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2476376885000313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1266867444019768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30221963719244094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2809959021301044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.054211517457206815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06052469416402295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.973263426004759, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33063760367746253, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.615330902472904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5280411248314976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5600800558316053, enabled: true}
  - id: 3917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1399389897389751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15023004622234548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6603028214886455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2478006416285348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08293199116998284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.682807822793345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02100580739182928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4096882900116922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.47732461127971676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4234988654720438, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2862573804200381, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.2765811187356535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.914711262893376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.411889592477382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5352455360164834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1438576847636455, enabled: true}
  - id: 3918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2679682281275366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15023004622234548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7560438889098586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13593442113039567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5602331742321204, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450162055219888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5995250039664195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0756814860710229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4887561974156435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4984632317177189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6732606983905174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2881010770118035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.973263426004759, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.759753334989721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32146716507771556, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.537198418206327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.056339630921062, enabled: true}
  - id: 3919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.033121911213947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7560438889098586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3218815983967677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6076078685616287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2037319196209219, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4763470223526421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15596192938088846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4887561974156435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4984632317177189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6898111338694253, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3902216634763229, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0744857123955631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.973263426004759, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.707782246576226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4075332466025998, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.068694483841367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5352455360164834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1438576847636455, enabled: true}
  - id: 3920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2679682281275366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5975156586146096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.686959392485564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2478006416285348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9869858059512129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9956845102811401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6987436667395622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2809959021301044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41898521210194895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6665286067264224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1026148246916474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7227340047647175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.973263426004759, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3454766819728259, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7174185206363025, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.399278402620384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5352455360164834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.457704897836017, enabled: true}
  - id: 3921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2679682281275366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5603333125075931, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13593442113039567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1386371866077156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30221963719244094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9442109872449507, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6636291292799326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0614245690996813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.47732461127971676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8057937825062439, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.26601095815830467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.294673659096421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0419954961183906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2161654254020595, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.457704897836017, enabled: true}
  - id: 3922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3311627016417864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5761084975811824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8867493904093575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2885679585521062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4887561974156435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7131114991911995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1807467283584439, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9048164243547683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.009480571140365546, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.208377770706813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8732064641304143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.615330902472904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.068694483841367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5600800558316053, enabled: true}
  - id: 3923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2679682281275366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.686959392485564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2478006416285348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7378577155307366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7428626371674103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30221963719244094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2809959021301044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6665286067264224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6898111338694253, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9331701965538699, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11605870451800065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.973263426004759, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7174185206363025, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.399278402620384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1438576847636455, enabled: true}
  - id: 3924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15023004622234548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0414996591974632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5517214521643301, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2802696719547921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.143920634778465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6146688691195973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.47732461127971676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5307370790477892, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.2765811187356535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.615330902472904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.399278402620384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.31469702310625824, enabled: true}
  - id: 3925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.686959392485564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4261249739546584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.30314580955286163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2809959021301044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6251673175373632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5295862665344258, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.519415301339373, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.194062445080222, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.080651991995063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0165581951823492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.850399137430563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5352455360164834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1438576847636455, enabled: true}
  - id: 3926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2151118756439616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7174118925565071, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0302888056001374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.993004485452969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.615330902472904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18529107724180383, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8963256964716402, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5600800558316053, enabled: true}
  - id: 3927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48928323610512936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0511988221928945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2809959021301044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6251673175373632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5295862665344258, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.703614183184152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.615330902472904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5280411248314976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5600800558316053, enabled: true}
  - id: 3928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2679682281275366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2476376885000313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3218815983967677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47095920656481716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5896066042003629, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.009715940692974545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.243211331490232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0246891483119343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5695646994869474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.85679317486496, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23967678508170187, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.973263426004759, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4075332466025998, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2161654254020595, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6881488543946482, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.457704897836017, enabled: true}
  - id: 3929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44063260172425917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09017146144179461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8682572689806638, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7751534912551998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.703614183184152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11341001023990427, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5280411248314976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.537595825783572, enabled: true}
  - id: 3930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2679682281275366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6362941280209911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7428626371674103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6826068574413242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6847648222631662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6665286067264224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.47732461127971676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6290503837243029, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.26601095815830467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.973263426004759, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.32981730360367484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.615330902472904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5035271957350965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8876029962388826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.457704897836017, enabled: true}
  - id: 3931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8862898610756553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2398042850741111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1612580695818258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.343771844879113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6455908862906067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2809959021301044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02100580739182928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9618313303321835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5115132444460414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.8861620951799596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6310739611540102, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7174185206363025, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9903513412332987, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5352455360164834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1438576847636455, enabled: true}
  - id: 3932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01367574423391621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7560438889098586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9161757163389623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8319251673458687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4887561974156435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0246891483119343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1807467283584439, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4583708850594574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.7833577461972356, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4075332466025998, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2786881474077938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1438576847636455, enabled: true}
  - id: 3933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1399389897389751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7915176289085482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.686959392485564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.343771844879113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6455908862906067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2809959021301044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02100580739182928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4984632317177189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5115132444460414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19411127183072474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.703614183184152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1654104645299046, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.147983930868984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.399278402620384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3245962002739716, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0864345419897623, enabled: true}
  - id: 3934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2238126534932634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5362400354192234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5290904406756356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5478596784062251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.300600418790492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3152228335800098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9391621736371087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3243627951144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7717653175839536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2980931916193355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6131541365571933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6167053198774435, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.752563916931321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1283337660816282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1775530540997017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9602995590121046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26732066144374156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 3935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.899428563616141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5317290087134667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2303358600662442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5419101149431282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3104396296290804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08150060547052806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.881001755279114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3289202546334216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1178449364487704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9620633480974641, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.482137555535402, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.704019568557148, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.32482134036511945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4150911026050483, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40073013883325576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1365616852151272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.778025322872269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.153269363123391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 3936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7506399549381448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8231511548681825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9186998121095227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3557787063245592, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8652915839100712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1314518728107239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2911623424117575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.152524044310229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6388105062355853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2628290237409021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7653847662841078, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.704019568557148, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.36502635949583506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0031353880109037, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2013805675377845, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1365616852151272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.1141913621224138, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.333352862599821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 3937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7506399549381448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8231511548681825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3998388666146024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5419101149431282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3104396296290804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.006284925522774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8186576982668727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3289202546334216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1178449364487704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2628290237409021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.482137555535402, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.704019568557148, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7071175324219984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7965382888815604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7381583167562329, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.588344889935038, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.778025322872269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.153269363123391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 3938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8928826611826395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8231511548681825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5290904406756356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3557787063245592, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3104396296290804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.006284925522774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8002019870271293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3289202546334216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6388105062355853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2628290237409021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.482137555535402, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.704019568557148, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.32482134036511945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0031353880109037, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2013805675377845, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1365616852151272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.1141913621224138, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.153269363123391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 3939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7506399549381448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5362400354192234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5290904406756356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3104396296290804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.300600418790492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2911623424117575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9391621736371087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1178449364487704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4839309302677464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.482137555535402, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2171151619518592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8505198495472119, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8397191948258804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7356705161561705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1775530540997017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9602995590121046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4177690774401275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 3940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2238126534932634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.839823832140875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5290904406756356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5478596784062251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.089209313485781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3152228335800098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9391621736371087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3243627951144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7717653175839536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2980931916193355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6131541365571933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6167053198774435, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1923009336992867, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1283337660816282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1775530540997017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9602995590121046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26732066144374156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 3941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7506399549381448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5362400354192234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3998388666146024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1578388171043702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33556738320375923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.922577122896827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2911623424117575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.197023339172593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7922343960585236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7717653175839536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.482137555535402, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8020603049336917, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.32482134036511945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7965382888815604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06445586616760646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0616085270749345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9602995590121046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24213454607147392, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6709220558379446, enabled: true}
  - id: 3942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7506399549381448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8231511548681825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3998388666146024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5478596784062251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.006284925522774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2911623424117575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9391621736371087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3243627951144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7717653175839536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2980931916193355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6131541365571933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.32482134036511945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2354267324326056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1283337660816282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1775530540997017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.778025322872269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13635576267969649, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 3943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0692731373917832, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8360841768044995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5290904406756356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9505621605059384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5478596784062251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.300600418790492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3152228335800098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.963424528881673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3243627951144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7717653175839536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5429628914914464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7183036955858335, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.818266975205042, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.752563916931321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1283337660816282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1775530540997017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.479266262034216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26732066144374156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9599292838696989, enabled: true}
  - id: 3944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.960406366586684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17158685440552945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7219516324505468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29870745502743545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6349853750977723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7167651241520994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.262721310403499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0313780674367323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7792354010613975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33347036476804437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24667770423773203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42752095994636696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6210350308533488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4202021398026825, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2045882060337375, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5087481245242567, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.202364372540101, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5049762131341582, enabled: true}
  - id: 3945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2148845626744986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3143971293176866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7219516324505468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.360102616080519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1015366246680588, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6349853750977723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7167651241520994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1818550993405106, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9448954316854143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7792354010613975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33347036476804437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4532176407250428, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4252750459920589, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9431970852279752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4202021398026825, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1314584103066183, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05203689945805587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7226854569981034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.202364372540101, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5049762131341582, enabled: true}
  - id: 3946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.960406366586684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18852288264791672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6144089835145436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0754445844572087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8958463525046102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.904548148985223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7167651241520994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.171205484445594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.124613257866992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40233426980432796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4066040866516953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24667770423773203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9825618387442363, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5360007357227863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27754622578897703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2295812339254488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.202364372540101, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.022658590982605344, enabled: true}
  - id: 3947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.960406366586684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17158685440552945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.443528365853987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12724180568934676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6349853750977723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4653619654756194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4240088335848697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9972774511604223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4349940976695159, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39613081111829374, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24667770423773203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42752095994636696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1455566472752334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2148508119478283, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.45199352342706156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8019430067138045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.202364372540101, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5776112479849045, enabled: true}
  - id: 3948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.351375276197936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3143971293176866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0154584816328076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7633939190507415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1848889565221591, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6349853750977723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7167651241520994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.262721310403499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0313780674367323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7792354010613975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18384079838404974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24667770423773203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42752095994636696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9431970852279752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1314584103066183, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.002229059906392737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40453778013178854, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.202364372540101, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.024133378229411195, enabled: true}
  - id: 3949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3852429279903786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17158685440552945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7219516324505468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12724180568934676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6349853750977723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7167651241520994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.262721310403499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9972774511604223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4349940976695159, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.652037128335386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24667770423773203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7600813424770501, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6210350308533488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7764576599612347, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6959224323106907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2045882060337375, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8019430067138045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.202364372540101, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4915613069319678, enabled: true}
  - id: 3950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.960406366586684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.025921459772354938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.753054182580943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8378710209466944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12724180568934676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6349853750977723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46097413005994614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.941252847281391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9972774511604223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0568971742737334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33347036476804437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43521430618790835, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42752095994636696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6644690828777389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27754622578897703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8019430067138045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8696091026732344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5776112479849045, enabled: true}
  - id: 3951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.960406366586684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17158685440552945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6144089835145436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3552288736738958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.93103948703467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7167651241520994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.262721310403499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9972774511604223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4349940976695159, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33347036476804437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24667770423773203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42752095994636696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6210350308533488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.45199352342706156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25305205655947205, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.202364372540101, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19626721507808625, enabled: true}
  - id: 3952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9348954860066176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18852288264791672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.443528365853987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4049578559444429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0956825419426569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.904548148985223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7167651241520994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4758633106808983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.124613257866992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4349940976695159, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.38714949304686813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12961527574307066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6482617509094901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6644690828777389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6418303771744804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.417631026821225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.202364372540101, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005890603815872253, enabled: true}
  - id: 3953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.960406366586684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17158685440552945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4070150899788374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36494794640874045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29870745502743545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6349853750977723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7167651241520994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.262721310403499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0313780674367323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7792354010613975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33347036476804437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6593507662854593, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42752095994636696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6210350308533488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4202021398026825, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2045882060337375, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5087481245242567, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.202364372540101, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5049762131341582, enabled: true}
  - id: 3954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.960406366586684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29471609263306586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7219516324505468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8727872641895361, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6349853750977723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7167651241520994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.262721310403499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0160995084681197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7792354010613975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33347036476804437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24667770423773203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42752095994636696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8909359428316734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4202021398026825, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19934268573177943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5087481245242567, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.202364372540101, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5049762131341582, enabled: true}
  - id: 3955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.960406366586684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17158685440552945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.443528365853987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1968927526244326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.035077237247242404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6349853750977723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0434381305519895, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1428693982002596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6836750220648902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4349940976695159, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33347036476804437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24667770423773203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42752095994636696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5911175020052357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9305694051172417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8019430067138045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.202364372540101, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5776112479849045, enabled: true}
  - id: 3956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3060972055120965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13602528455860874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.473823417794764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0754445844572087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6690414707442043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.904548148985223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21321427851966135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.262721310403499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8612032313192453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7954297483396217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4066040866516953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2872152768020078, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6482617509094901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5086538303122046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8836195763611991, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27754622578897703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2295812339254488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919307462610236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04215252965876529, enabled: true}
  - id: 3957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21699516971634503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9817932762396615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6971382193932765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4899276712337235, enabled: true}
  - id: 3958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9879140266591193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8702989690148744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.636421806928714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.054450035204843726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38780046219418385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2136010702979067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5658634542414247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7409305043880914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7583837559709833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6617985974902283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.377826126984778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0398280663984899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9862375089602808, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.396056563445001, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8601766517170573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0287468648660494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7238272272828863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9405531745959231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8394336526165922, enabled: true}
  - id: 3959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2455117199019512, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2200384402885332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.540447857395805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6295024451736032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5427453147304011, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.460232717973718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871432597840558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4707897151920556, enabled: true}
  - id: 3960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5089992971931439, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9943484283704143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2552491745277579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3055583858133284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1745407780902371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.772961511179046, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5828883110322431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9039486038040826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11529556456421401, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7484336705932382, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20377265068100126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.460232717973718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.200316691343353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42020396119236575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871432597840558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13480159392963903, enabled: true}
  - id: 3961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9879140266591193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24156631246018223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0014322545763603145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9883488490485259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0594187207483312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.069933856152992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811406171008906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7924657163912859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8601766517170573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9405531745959231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8394336526165922, enabled: true}
  - id: 3962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5089992971931439, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9943484283704143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5656507136347072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1745407780902371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5658634542414247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5828883110322431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9039486038040826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11529556456421401, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7484336705932382, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7781514383465034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.460232717973718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.200316691343353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25072680278599485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871432597840558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13480159392963903, enabled: true}
  - id: 3963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0067378992906524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1674040463195446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1366844454649525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9713487342053092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1086606183165495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22897525788422557, enabled: true}
  - id: 3964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5307461626380487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5658634542414247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21699516971634503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9039486038040826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11529556456421401, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.857027584432912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20018440348542543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9817932762396615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3602429025827127, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3250173406840077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6971382193932765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4899276712337235, enabled: true}
  - id: 3965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6044454000191177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0339919743434034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5556351599506778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07649533315792811, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9039486038040826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11529556456421401, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.365139038938025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.692047909104413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.460232717973718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.200316691343353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6971382193932765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13480159392963903, enabled: true}
  - id: 3966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9879140266591193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23311978939444833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24156631246018223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0014322545763603145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38780046219418385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27717036154678043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4716104552175547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7409305043880914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7583837559709833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.47732461127971676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0398280663984899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8601766517170573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0287468648660494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.536507262655604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9405531745959231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6234546123125777, enabled: true}
  - id: 3967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1663789719218274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5656507136347072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1745407780902371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7458755276680347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5828883110322431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0851059002015706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6267194005055459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.41965077990624255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1366844454649525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.200316691343353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3787882726606262, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22897525788422557, enabled: true}
  - id: 3968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8896859559874652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13068245149362168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24156631246018223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0014322545763603145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38780046219418385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.014804882897657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5658634542414247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7409305043880914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7583837559709833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.47732461127971676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0398280663984899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8601766517170573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0287468648660494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.536507262655604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1247038919747367, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8394336526165922, enabled: true}
  - id: 3969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23311978939444833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24156631246018223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6392766693252807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38780046219418385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7458755276680347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21699516971634503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0398280663984899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1366844454649525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0287468648660494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.536507262655604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6533722134282582, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22897525788422557, enabled: true}
  - id: 3970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.134121789067296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3398677650369255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3933870145769818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5656507136347072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38780046219418385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5658634542414247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5828883110322431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9039486038040826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8338983205678294, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7484336705932382, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18261702457397166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3472168181711353, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.74763451056673, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2362906564121583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.200316691343353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2973258107427776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13480159392963903, enabled: true}
  - id: 3971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5089992971931439, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9943484283704143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5656507136347072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6139143762546584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8302264620030451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5658634542414247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5828883110322431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9039486038040826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07144191720279063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7484336705932382, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4934122924700929, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6916807482617156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07998188533551942, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871432597840558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13480159392963903, enabled: true}
  - id: 3972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9879140266591193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23311978939444833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9054631355873866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0014322545763603145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38780046219418385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05235809895648863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5620068821124061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7108684710481321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7424349067785347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.47732461127971676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0398280663984899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.746563697060947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37578981017906304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0287468648660494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7527508511635532, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9405531745959231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8394336526165922, enabled: true}
  - id: 3973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.481720639257749, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6030305916706524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4185561323183432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1285925995712787, enabled: true}
  - id: 3974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6086666539885959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.061213303621874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5402171496748847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39617906535744973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1661688556092662, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 3975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.021475259695045434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8127432291830026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26403469268366053, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 3976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11093655090843602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3743969122871895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.5404021242738954, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 3977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7327778008441281, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0919445253896276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.355994657701804, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 3978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4270855827533127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.606087117482558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28128067501322906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.003194143055063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0914247799487504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3468865080470542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2577861187531297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23882337397383746, enabled: true}
  - id: 3979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6902061727478292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8079064011342254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6196237719719202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4702448225629665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4721285389006591, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17606998691397258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.227721892910323, enabled: true}
  - id: 3980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1961456638811414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5920408061985567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.927687174182983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.314970379010502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 3981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4145473498904093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0193295225006345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4570161346673391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.726070750366883, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4873082699528601, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5029829062665088, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2936563498946322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.397135726342577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2472232621978583, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36337288058983147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 3982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7600855263671793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6656586765007488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5099218771363252, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0258573470694112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9125159772194094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07927404196691434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8218123170594972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6716583106665308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.025034077091323825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1342318714987822, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8602941555981396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0001678356947905, enabled: true}
  - id: 3983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6968624395847304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45467465975584465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5445468925935251, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.513946591413249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 3984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0332520884555116, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0844580183780717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5824531906721061, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7249713752085885, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.731112201191733, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.185594009891086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 3985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1200098740592814, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7429825775609908, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.8754062490479515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3198797937561024, enabled: true}
  - id: 3986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4032158331226254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.70171099903392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.062164147483173254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 3987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2308261153875109, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5707058332960206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7588425939526644, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7435321674343625, enabled: true}
  - id: 3988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4177358907945552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6926985967552588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11920497730970359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.022696517068313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5734570907708305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.49939780811855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 3989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1343156796920173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3199995186708742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.785944634053994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23856193333221737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4172512511872974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497027118963836, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.590411198866578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 3990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0464188021967191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1679958312947867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27976769595536166, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.934530237730285, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7754627061937107, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27843113313527956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.381896960309501, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7484049800904966, enabled: true}
  - id: 3991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7375005455173809, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1490103014140836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7414290748889913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6024531330170415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2104125930944257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6828403027691117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0733847336365866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5266511019158469, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9926468568832759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1315833069842396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6739574841244032, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8508941380666526, enabled: true}
  - id: 3992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.240390055257901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9608809138809522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2700604860247227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0035511673408446104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3493408065306632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24542091834840218, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8028548831285566, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20888113637150332, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 3993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08735630377798587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.966141969278051, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9959563132730685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0411129018194925, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2648659503536416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7291382836285965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 3994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7254819522956626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0738929186865107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8912172873763327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03902502228514315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6486864033016903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2610955032414265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.955208508874412, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6815598506819309, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.838533755670856, enabled: true}
  - id: 3995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9493503643568802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.696304567833339, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.462982137443157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3228622909621848, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3671483534936412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.262000093557456, enabled: true}
  - id: 3996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7452063215731646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1189199161553995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4205982992077511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.257359971816476, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4874949608016841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4394516565308053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 3997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.209006494365857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8323066433608142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24678457794173975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7779671077104244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.134130284363164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7560329823129177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 3998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3114428397552595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.720679831713077, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0321539873746324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3218371625372654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7076651157693388, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.07810445326932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 3999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4063849507488166, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.052851821903276565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22579114875052636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6783272160619833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6145822973722408, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 25
    created: 0
    members: [3900, 3901, 3902, 3903, 3904, 3905, 3906, 3907, 3908, 3909, 3910, 3911, 3912, 3913, 3914, 3948]
    representative:
      id: 3807
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.9601914205031288, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3021613089620496, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.10493762108683939, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.11153660709466684, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.6367555937057963, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.4537255905216506, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7845241518161044, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8805015421177459, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.12006508761475532, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.26394454947107315, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4580676178895414, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.08520629920094, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.325996523488254, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.23266290440150916, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.971186892443905, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3077475949520854, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.40487438124452113, enabled: true}
  - id: 1
    best_fitness: 10
    last_improved: 26
    created: 0
    members: [3915, 3916, 3917, 3919, 3920, 3921, 3922, 3923, 3924, 3925, 3926, 3927, 3928, 3929, 3930, 3931, 3932, 3933, 3966]
    representative:
      id: 3833
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8665705675273615, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2650069225270442, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2809959021301044, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4235587420643925, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.47732461127971676, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8002331525686368, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.615330902472904, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.399278402620384, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.5600800558316053, enabled: true}
  - id: 43
    best_fitness: 8.2864709553187
    last_improved: 33
    created: 33
    members: [3934, 3935, 3936, 3937, 3938, 3939, 3940, 3941, 3942]
    representative:
      id: 3853
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6065742110193117, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.5580058117934295, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5290904406756356, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.29376788472970405, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3104396296290804, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.006284925522774, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3152228335800098, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.3289202546334216, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.819218408285192, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.24604027370818293, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.482137555535402, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.684789009910109, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.32482134036511945, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.9099104533581155, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.19256551497047525, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.1365616852151272, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.4119387745243914, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.153269363123391, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 44
    best_fitness: 7.334650825522397
    last_improved: 37
    created: 33
    members: [3944, 3945, 3946, 3947, 3949, 3950, 3951, 3952, 3953, 3954, 3955, 3956]
    representative:
      id: 3867
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.960406366586684, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.18852288264791672, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.6144089835145436, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0754445844572087, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3552288736738958, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.904548148985223, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7167651241520994, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.262721310403499, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.124613257866992, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7954297483396217, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4066040866516953, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.24667770423773203, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6482617509094901, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.6644690828777389, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.27754622578897703, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2295812339254488, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.202364372540101, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.005890603815872253, enabled: true}
  - id: 48
    best_fitness: 10
    last_improved: 37
    created: 37
    members: [3957, 3958, 3959, 3960, 3961, 3962, 3963, 3964, 3965, 3967, 3968, 3969, 3970, 3971, 3972]
    representative:
      id: 3886
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.5089992971931439, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9943484283704143, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5656507136347072, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1745407780902371, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5658634542414247, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5828883110322431, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9039486038040826, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.11529556456421401, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7484336705932382, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.460232717973718, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.200316691343353, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0871432597840558, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.13480159392963903, enabled: true}
  - id: 49
    best_fitness: 1.252909058866712e-14
    last_improved: 38
    created: 38
    members: [3943]
    representative:
      id: 3804
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2238126534932634, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1097547669157013, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.277145887054824, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9109218372160811, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.5838649376584915, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3152228335800098, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.373164768186241, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7845241518161044, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7717653175839536, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.2980931916193355, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8427745520297772, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.4208662977165076, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.752563916931321, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.325996523488254, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.1775530540997017, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.329110390674811, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.38769926956855266, enabled: true}
  - id: 51
    best_fitness: 5.292984667297951
    last_improved: 38
    created: 38
    members: [3918, 3973, 3974, 3975, 3976, 3977, 3978, 3979, 3980, 3981, 3982, 3983, 3984, 3985, 3986, 3987, 3988, 3989, 3990, 3991, 3992, 3993, 3994, 3995, 3996, 3997, 3998, 3999]
    representative:
      id: 3829
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
champion:
  fitness: 10
  generation: 13
  genome:
    id: 1370
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9988441295338903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4178687716369005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6526046012297673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0888709061827186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05926719776917236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2957373547873511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14828058876823796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29501676178014913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8168570538202993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5591560069243806, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9538617315619322, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41563148615589984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.369380384564632, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.392942430875779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1020059246482181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23049316042119627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7651019166430835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2897383532469875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6267202776920853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4907327705071943, enabled: true}
history:
  - [0, 0.9550436630060014, 0.027169470649466322, 0.1344560688573695, 0, 61, 3, 6, 20, 0]
  - [1, 2.4332776570535444, 0.04212969266989451, 0.26469682969592606, 0, 113, 5, 6, 20, 0]
  - [2, 2.4432119412436633, 0.060968739699438876, 0.34882252374363826, 0, 244, 6, 6, 20, 0]
  - [3, 2.4432119412436633, 0.09018261962996464, 0.36960045803228525, 0, 300, 11, 6, 20, 0]
  - [4, 8.677460629166427, 0.8122109165327669, 1.7107210398484411, 0, 430, 8, 6, 20, 0]
  - [5, 8.677460629166427, 0.4872922349327351, 1.4115469327696768, 0, 500, 5, 6, 20, 0]
  - [6, 8.677460629166427, 0.634621696495123, 1.5114966543538992, 0, 600, 3, 6, 20, 0]
  - [7, 8.677460629166427, 0.5371634099364155, 1.3982735644439555, 0, 700, 4, 6, 20.01, 0.01]
  - [8, 8.677460629166427, 0.9080670456078817, 1.7049283143711895, 0, 800, 3, 6, 20, 0]
  - [9, 8.677460629166427, 0.8976699671691121, 1.7848598220425407, 0, 900, 3, 6, 20, 0]
  - [10, 8.677460629166427, 0.5958048170602628, 1.5108104142118952, 0, 1000, 4, 6, 20, 0]
  - [11, 9.579316562654386, 0.9053121439763941, 1.9921035864390002, 0, 1111, 3, 6, 20, 0]
  - [12, 9.579316562654386, 0.784304089563999, 1.8635150309145831, 0, 1200, 4, 6, 20, 0]
  - [13, 10, 0.8198012213707448, 1.9224821223408997, 0, 1370, 4, 6, 20, 0]
  - [14, 10, 0.9157996550256349, 2.071353871865059, 0, 1463, 5, 6, 20, 0]
  - [15, 10, 0.7199522396946979, 1.7195135505896098, 0, 1551, 7, 6, 20, 0]
  - [16, 10, 1.14678570114265, 2.171159372006607, 0, 1635, 7, 6, 20, 0]
  - [17, 10, 1.3035884979276313, 2.6101551258077906, 0, 1732, 7, 6, 20.01, 0.01]
  - [18, 10, 1.3913903052136283, 2.873918921199379, 0, 1830, 7, 6, 20, 0]
  - [19, 10, 1.2814172124813288, 2.4135173715722846, 0, 1957, 5, 6, 20, 0]
  - [20, 10, 1.3747576551102991, 2.522257652521225, 0, 2055, 7, 6, 20, 0]
  - [21, 10, 1.4552549021093037, 2.700683865477598, 0, 2143, 6, 6, 20, 0]
  - [22, 10, 1.2665140643327346, 2.367769724563019, 0, 2242, 7, 6, 20, 0]
  - [23, 10, 1.295463409837158, 2.8105520231869168, 0, 2348, 6, 6, 20, 0]
  - [24, 10, 1.3116759780179186, 2.697466256917058, 0, 2442, 7, 6, 20, 0]
  - [25, 10, 1.229167146902137, 2.4942257998818214, 0, 2512, 5, 6, 20, 0]
  - [26, 10, 1.5816635809674326, 2.859581481553273, 0, 2600, 4, 6, 20, 0]
  - [27, 10, 1.322002869365344, 2.7302705097084585, 0, 2700, 5, 6, 20, 0]
  - [28, 10, 1.1394171573126763, 2.690171022957694, 0, 2800, 5, 6, 20, 0]
  - [29, 10, 1.435497011026925, 3.012880791809288, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 1.7878082685351904, 2.8440453805650736, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 1.8650007430218718, 3.076388208232624, 0, 3100, 3, 6, 20, 0]
  - [32, 10, 1.315017039984763, 2.8353043667498516, 0, 3200, 5, 6, 20, 0]
  - [33, 10, 1.6821823813332029, 2.833228128175129, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 1.7272757333688926, 2.8520204076625535, 0, 3400, 6, 6, 20, 0]
  - [35, 10, 1.4216581808124191, 2.409362533673857, 0, 3500, 5, 6, 20, 0]
  - [36, 10, 1.5417529101411451, 2.491241881103302, 0, 3600, 4, 6, 20, 0]
  - [37, 10, 1.0088534470908601, 2.0437063623535274, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 1.3985148933429121, 2.5168527148476096, 0, 3800, 9, 6, 20, 0]
# checksum fnv1a64 aabae351c212d353
