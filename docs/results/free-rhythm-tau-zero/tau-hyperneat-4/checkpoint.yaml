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

rng: 13697780212245141781 9412048084622788235 2127734487670322902 16225290192569910346 6382657509749969071 18385036253072057289 10127351897007773771 3873677816861299167 17424783129413480371 16417967760093965421 417872676258220123 12122626495351954701 13313856128313053869 8094238625997077559 15636993724041330841 9284172896944846319 8083220877741225753 13821082483639051949 15599190523914214748 16975816310514629723 12400542391732782915 10367389638433441688 11604852778066095458 14501435986735852798 16563207269399071855 14236364584000039364 1056190636768519360 10284954636122099055 6111140128529416299 5038072751194243470 381432926414133329 11728943321395993046 1771893008789861831 13580310090282756421 8658599904290439911 6342701488832883528 10020542349128855692 1902405727982155118 9608822492851280320 12426689037938790743 6355738560859034393 12060571984290368167 13512571490006932505 11452710508811475951 13152942363749350160 1364329369301962389 4957708438608255129 2322928875427467220 8391381307665130666 4466782778878857375 11853266058062517248 4145540053193486932 766753738328678614 2517685001104032812 13426937682411470511 12626153960965468101 15296344488750811660 3218562412305704029 13239131498314262023 6894439845642550147 8492247580002509778 5383019384768127243 15036119038990930313 4262874047046671888 315540227798890873 6254895525124741508 10509443484731927619 3632748556555887083 15663784774944612458 14471752993655639080 4763514230114120890 13667336200348439066 13124112708098758973 14660515062053458679 13983544641554583558 5218588006593699093 7989300409136559834 2180848536675780344 12323157107067935482 565697990490746557 14487760608585042835 13531781485881223672 6709316563923566046 10616219374941619747 7244795647321042770 5366777116383693231 2415732812195224081 6914698820811915871 14258964280503872278 2336417003872215109 15879674027423881622 10846950131140351065 9355490579068798451 8372354454476806101 11678178251408712166 502290422948275592 7951949449909702208 9658995237071478763 12938517527706244209 4547574507459610658 10483611719112681936 17815444710973251148 14456285939313279972 11438750182406388012 12391923455927045014 6342902273778221922 7524592055725851796 8581848988763811600 1545403626266790308 13109644388444671578 13365865639127450634 317142616621707006 16779455188448797930 1007226320850439063 8088345544881296551 9178295284193987943 9309291377351233749 17490889542397209939 6825395860610918062 2531694042685470459 8664201631392475272 14706374291850173453 15513415942030838915 357247247113342406 8077971211013200450 2449188545509854999 10893015738134129250 2071942983657759691 10753141461691783151 3246246405276980214 11971451236908028456 6009020292409427163 9748999071789463886 3983954159046456536 13868615197300093425 123390520665482854 9540311478095115901 4257022774646630054 14034304246039908317 11994644731441207319 6736298891005339695 10925203326209142679 12457956511089179520 2470152996845636186 16071459955558821589 14418544150983591244 1420240466904750394 9208996468296927289 16412250278561329808 9306522294943724175 272797722868150491 17180108991665039827 1494353244011685801 14360323699117195293 4039251432262727788 12472008747656805646 7718156596268517639 3942092883309235489 12620876023260930265 14456793284205811033 7106582129573584297 5172034108208690436 10561890190440355736 6914165250437382140 225981061473040603 1525805529250328621 396577375921622046 4122522823934993017 9844293081853899740 15156759262862531198 10377667961017726660 12194511511892286650 13776027181055344177 17299695522168016254 10261100522492064844 6600054845199610595 16390244290818605179 3565033509751287591 14299368743229762118 9496397929576972429 3772622844152935430 4062939693850354797 3822115459240455865 4348939566730731780 3266591670700208973 3454095242130459291 8189120318198389320 17403358891388815396 3913593542469739179 5524346686074970442 11061187990831321993 3620796199283717661 12374885787894312217 10808470224371090729 18313189760206650082 319272694968334756 4980717852652203067 17313923893863226394 11551797058044198307 13466599885809867842 15151192105474321071 16650522609939195214 9066721668387874137 661038807575715556 3724658753558815883 14814184513437114499 8963977509099721578 7625834460913127338 17643538985355836013 3319283824555912144 17731856091773258912 2972002389176727387 11792840008704953621 12193726180394529527 7748367888767820734 13286820578500745626 16687485426174661678 8762433844985168671 6095451812237150220 2505231577790828374 3751232943241165519 563946351593691549 11786937889386762897 11074161296504858606 15695131728429972340 5135786390795360927 14135726525434019298 16834415478428749996 12597321235318768700 14896134138150845442 7573550193046244956 2218357504825210685 4905545094454807911 15319799808182095673 7748470721179716864 13391493520744598030 6523692945936139990 5458598175281596567 12348125342475843754 3258839817057357961 7278128787844026080 16835052692699026298 12095480407304261891 3256108682823782975 3101939872301822378 14816913558085352703 7317212498667679597 1315422347291110377 5369532621030547145 295740017056159701 8015212479227612873 1870356418981345109 16634351471842973990 6985968954928801613 8186101186200310518 2006843188606514933 17365979348094950895 14521311796861719410 12919377775233767965 9595458365376262952 13631763208194848216 583152323317108604 10571847016958447526 14811473996002436735 10980835338193706325 10147960213338004655 15328511751326661304 3135349290733969368 5079022144417289884 15878233906492870121 7795905399324542581 16194306307080356152 6998292629119206684 12889238978838669887 1584905491832403035 10842638980278717118 11235814334451166608 8310321163626401812 14778048634389659978 1469333840316307320 10520221424344323748 7381156164735686549 12865497474674776391 10650791904926100337 3580353477053673203 9418436873862724165 16129760169549425411 16185299020223687694 6511193407609310060 1609321202357073116 998925183736549470 1962219219796719643 1447394851679142540 11137517290349278296 16416272731870485318 13668013479449499065 5785977145945784049 13838576052439754298 2504465253183419244 11419959846955736122 7698453660525268663 18122807791020459474 10660115045179397201 8213667911099892252 8671372087688569507 9362790197588718646 5786728851535019127 6306383177796627317 13304977736093551691 12371706342755319319 505317301560931323 7723573694342916205 37
next_genome_id: 10100
next_species_id: 144
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 11, 24], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 22], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 12, 26], [9, 7, 21], [10, 7, 23], [11, 8, 25], [12, 5, 27]]
  splits: [[2, 8, 11], [3, 7, 10], [4, 5, 12], [4, 7, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10876103072168197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3005084719393967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.359395094242598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04931252137948716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4736128436983489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7339177778752426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6766920383203148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.060170927678078, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5062583372869716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2038701232389597, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8762795262560955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4799390528984525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3284858089806566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7008101762993653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.802791783238263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5547247650123669, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7365597306317031, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15600693928212003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3371307399577974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7267557414681485, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14053224744179557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1450390940911532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.15956404972767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7138591727701655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4736128436983489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5464317515624233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6766920383203148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1814578155044801, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9961061426481406, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7402109736150275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46352976169010174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09377966246852786, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3284858089806566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7008101762993653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.550184209343571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37435019608819287, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04540075449263142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.669872667722389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3959076961748269, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7267557414681485, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10876103072168197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4300562690723593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.359395094242598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2585774864159578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4918828941393678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0413372286513451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23971337369861595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6591190454738477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6762427809082292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3183794751151865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8762795262560955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4799390528984525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6458035335513288, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7008101762993653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.802791783238263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5547247650123669, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6085452741626323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8875147860694171, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3771249428372956, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7267557414681485, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10876103072168197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1450390940911532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.419482320586944, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6621967842650165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2740888487401898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2303010670348025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6766920383203148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5872576140833903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6896294790985797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2038701232389597, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8762795262560955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0010813604621544293, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3284858089806566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7008101762993653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.802791783238263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5547247650123669, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7365597306317031, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03342297376350889, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8553078901647586, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7267557414681485, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4279720962409631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3005084719393967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.359395094242598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04931252137948716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4736128436983489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7339177778752426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6766920383203148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.060170927678078, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9114607731326396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2038701232389597, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8762795262560955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4799390528984525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4685628879365636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7008101762993653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.802791783238263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5547247650123669, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6309173673776183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15600693928212003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3371307399577974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.303198893976724, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10876103072168197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1450390940911532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.15956404972767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8764350309691991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4736128436983489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7339177778752426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23376189726668323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.060170927678078, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4543635434941593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2038701232389597, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8762795262560955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09377966246852786, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3284858089806566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7008101762993653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.802791783238263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5547247650123669, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.370289306438568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.669872667722389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3371307399577974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7267557414681485, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31621852664491706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3005084719393967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.359395094242598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8764350309691991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3439698941142896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5836274542234652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6766920383203148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.060170927678078, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9961061426481406, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2038701232389597, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8762795262560955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4799390528984525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6429010289434314, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40492263168099174, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.802791783238263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7204493842084568, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.370289306438568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.50025745189523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3771249428372956, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7267557414681485, enabled: true}
  - id: 10007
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10876103072168197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1450390940911532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.15956404972767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.664280627507339, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4736128436983489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0413372286513451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6766920383203148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9887654126524427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9961061426481406, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2038701232389597, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6320992839803516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4799390528984525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3284858089806566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7008101762993653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.802791783238263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5547247650123669, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.370289306438568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.669872667722389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3371307399577974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7267557414681485, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14053224744179557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1450390940911532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.15956404972767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8764350309691991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4736128436983489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0413372286513451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6766920383203148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.060170927678078, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20161188392130636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7345937739865525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.973305940477684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16038188950363885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3348978706241048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7008101762993653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.802791783238263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5547247650123669, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.370289306438568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.669872667722389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3771249428372956, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7267557414681485, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.154828458359304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.493165347576132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5352916860785766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17165167609124288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3674151017338745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2810366248676339, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7410489640259059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41170127976971505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1849813201694077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3328690331404444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0438464280469715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8363399158884188, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5942798318176081, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9494905309632685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2315830954509458, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8827595542960258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7342816590034791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2615823506049848, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23264311101023594, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4502393864775562, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.154459021119821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.493165347576132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8718204682657587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02335453564584436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3674151017338745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2810366248676339, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3798458519526233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41170127976971505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1849813201694077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7308907103573213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0438464280469715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8363399158884188, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1412907704691204, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345179967870643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2315830954509458, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5449713323207638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7342816590034791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2615823506049848, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23264311101023594, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0096695554473474, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.154828458359304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.493165347576132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1950149934482566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17165167609124288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3674151017338745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45599083926700046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7410489640259059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3776830633591848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7174267612273928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3328690331404444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0438464280469715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6173398898806219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5942798318176081, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.896896477360916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2315830954509458, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8827595542960258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7342816590034791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2615823506049848, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23264311101023594, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4502393864775562, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6658512151835954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.953118473863881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5352916860785766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17165167609124288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3674151017338745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10085584995976399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.994933844852602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41170127976971505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.571555998221826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3328690331404444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0438464280469715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2373365073112783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1611755396472816, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9494905309632685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2315830954509458, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5734838545407058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5769759290289345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2615823506049848, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20360260205897113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2752102039297837, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7132726069296746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.953118473863881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2666189599512523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21777709896306308, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1929759649819427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1105553219839191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9366037774728647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.64647579207084, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.571555998221826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0383405794448035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7019405420522182, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44047118288266734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1611755396472816, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9217247390445982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6728922381244753, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5734838545407058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.861077342722373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.820813743178002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.335390676092523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5828781101191872, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0973392852999182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.493165347576132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.56113595269575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17165167609124288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.00313414101538273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9386082976267243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33453696459598237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11724503474094561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.571555998221826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0432749762305222, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0438464280469715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6173398898806219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1611755396472816, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9494905309632685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6728922381244753, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8827595542960258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7342816590034791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2615823506049848, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23264311101023594, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4502393864775562, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2951773269431266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37546003280214957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5352916860785766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4744159703133831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3674151017338745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2810366248676339, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5952238528002881, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41170127976971505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1849813201694077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3328690331404444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9364050113562098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8363399158884188, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5942798318176081, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32685999818564615, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7761069224362752, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8827595542960258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.281060387277876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2615823506049848, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23264311101023594, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6925377010472363, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23893878413679182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.493165347576132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4868613820729557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1747283027294145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3674151017338745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5087239412587238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7410489640259059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41170127976971505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1849813201694077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3328690331404444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0438464280469715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6173398898806219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5942798318176081, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9494905309632685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2315830954509458, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7816276774306922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7342816590034791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2615823506049848, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23264311101023594, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4502393864775562, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4423208462683187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.953118473863881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.405524355241998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08010293661945374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5277626600105272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17337013057323095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.994933844852602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41170127976971505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22506568691706563, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3328690331404444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7019405420522182, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2373365073112783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5942798318176081, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7593339320980543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6728922381244753, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5734838545407058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19759408086405394, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.820813743178002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23264311101023594, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4502393864775562, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3947699877698843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4777303216726123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3332335294617685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17993003540028402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.222931711679949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6515813189343109, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7744571867623395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.005205974181301087, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6791385967522638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2775873642972072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5169566016283824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.503442630862727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2649819226060861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.28204924432586775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8648537688851194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5042254664344225, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3660861879853923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8134240390992666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1835531176672784, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7184603417185109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.107186584094161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3332335294617685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5638671935219075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.222931711679949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47565726518990836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15454412985145938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4617669378713085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6791385967522638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3312298878729587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6903360631567557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.095718245010936, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3870017141076374, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6853786395031749, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8795869337543312, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15117029949778674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8516721342729627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8130309819057616, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1835531176672784, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3947699877698843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4777303216726123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3332335294617685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.736280979731045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.222931711679949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6515813189343109, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7744571867623395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.005205974181301087, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6791385967522638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2775873642972072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5169566016283824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.049670927033642, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2649819226060861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.28204924432586775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8648537688851194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37404093447705755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3660861879853923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8073581962067206, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1835531176672784, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8181341231759842, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4777303216726123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8742699115539725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5638671935219075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.222931711679949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.017182347810136667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0074457987007026105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6741250441172424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6791385967522638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.370887300446214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45119853116930614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.095718245010936, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2649819226060861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.991898260334322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8795869337543312, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1381021157061031, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1550460444524895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8410560489716314, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5659391811506447, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3947699877698843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8108838849894209, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3332335294617685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5638671935219075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.222931711679949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7667505531378995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7744571867623395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7664413497660594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6791385967522638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2775873642972072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5169566016283824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.75568183315794, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2649819226060861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.28204924432586775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8648537688851194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8506356076998666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3660861879853923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2181008726850936, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7936109519960215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1835531176672784, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8181341231759842, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4777303216726123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3332335294617685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.061579509406681304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.222931711679949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2932642975624038, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7744571867623395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6741250441172424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26151645197995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2775873642972072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5169566016283824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.68854619947494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2649819226060861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5437143004522046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8795869337543312, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37404093447705755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7888256625618099, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1427409604827602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6687633805934644, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9571551705243836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9692538266906736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8603207618991233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17993003540028402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.864354033593482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.238731667489561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.010757626819172472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8941062766242243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6791385967522638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43564140175672184, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6903360631567557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.503442630862727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2649819226060861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6013560249726576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7342838824047877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6821150545253856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1868950439614776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8073581962067206, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1835531176672784, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6643462848545769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5803467148933978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3332335294617685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2559690608703236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.222931711679949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47565726518990836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.010757626819172472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0799346516837558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6791385967522638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4558550856304291, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6903360631567557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.095718245010936, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.722146096321568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4552557176699159, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8795869337543312, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37404093447705755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1550460444524895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8073581962067206, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1835531176672784, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6643462848545769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2078513571624587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3332335294617685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07558989576011275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2942629677171325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.137822929572835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.010757626819172472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2461922018070516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0475857590074455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2775873642972072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.94881372748872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.181731805473991, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2649819226060861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6013560249726576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6408129856488665, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6821150545253856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3660861879853923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8134240390992666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1835531176672784, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3947699877698843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9692538266906736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8455589348169392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17993003540028402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.222931711679949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6515813189343109, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.010757626819172472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3382816677698356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6791385967522638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0103694754651533, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5169566016283824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.503442630862727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2649819226060861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.28204924432586775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8648537688851194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6821150545253856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3660861879853923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.210622658193114, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.768052160292271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46634217853410775, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8181341231759842, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4777303216726123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3332335294617685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5638671935219075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.044517314523928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47565726518990836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7744571867623395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8953895878055929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7760381383068868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2775873642972072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6903360631567557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.095718245010936, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2649819226060861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.991898260334322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2431882508272074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37404093447705755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1550460444524895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8073581962067206, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9825965397442653, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6643462848545769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0485186687005719, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3332335294617685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17993003540028402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.222931711679949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4582405339510386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.010757626819172472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12170910785828792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8634998115168039, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43564140175672184, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6903360631567557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.2124302595131695, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2649819226060861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6013560249726576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7342838824047877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6821150545253856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1305602199056675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.36424851595171154, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1835531176672784, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7950802464130359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9692538266906736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2067931285723708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17993003540028402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.666513835769374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47565726518990836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.010757626819172472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0799346516837558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.420178177690483, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2775873642972072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6903360631567557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.503442630862727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2649819226060861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6013560249726576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7342838824047877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37404093447705755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1550460444524895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7967745807327749, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1835531176672784, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6643462848545769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0032051202468564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0485012890515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17993003540028402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.738944673732252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4582405339510386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.010757626819172472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0799346516837558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6791385967522638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20440088521075617, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6453628571562833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.503442630862727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2649819226060861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6013560249726576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7342838824047877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6821150545253856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1868950439614776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5544721461168064, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8073581962067206, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1835531176672784, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2994221796401066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5059501952164647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5560736417109, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05244256530665428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33348142967694216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8371389202270167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6119565079879763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5604331938532501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.200913857898374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2966878753405404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9284547514532844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.236223767776621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4759092453992726, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8498120984762351, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8170154914329906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8500045216408757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9209320158219333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5005431506847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.775369484524504, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7364724472432296, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25945686310789584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39698823955484075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.419134947740535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05244256530665428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33348142967694216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.347747098211706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.533800105756668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38400953000923965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.200913857898374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03240958976403131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22446917834810992, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.683687824146681, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2605910083077387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.35251300328593616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.864139249079563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8500045216408757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9209320158219333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5005431506847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.775369484524504, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4843793986861263, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2994221796401066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5059501952164647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5560736417109, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05244256530665428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8816663856761349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8371389202270167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3227224337689163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2772040034281631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.200913857898374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.741626113824142, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9284547514532844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.236223767776621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4759092453992726, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8431575593188223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.259692496849719, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.019932189934479552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6395820740332203, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5005431506847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.775369484524504, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7364724472432296, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2994221796401066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5059501952164647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5560736417109, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05244256530665428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33348142967694216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8371389202270167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6119565079879763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5604331938532501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.200913857898374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1460297611799009, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7430844422870253, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.236223767776621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4759092453992726, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8498120984762351, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.798651252352693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8500045216408757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6014483320986246, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5005431506847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.775369484524504, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7364724472432296, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2994221796401066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5059501952164647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2887393305842407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05244256530665428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33348142967694216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8371389202270167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5602826391986802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5604331938532501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.200913857898374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8350097499884512, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2017103544588723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.236223767776621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2605910083077387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8498120984762351, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8170154914329906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3653422035561047, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.902435535679984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.8829932553837274, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9764623822156927, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7364724472432296, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08169725699485161, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6440172175393032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5560736417109, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05244256530665428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4660419478511991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6610299474087156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6119565079879763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5604331938532501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.200913857898374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5297530922595184, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9284547514532844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.236223767776621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.710189821396833, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8498120984762351, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.670791888651656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8500045216408757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9209320158219333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5005431506847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4680172837836226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7364724472432296, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22529536180038817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39698823955484075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.419134947740535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36192266970209086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33348142967694216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8371389202270167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6119565079879763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2772040034281631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.200913857898374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03240958976403131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22446917834810992, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.236223767776621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9921989601534971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8498120984762351, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4046005209513988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.019932189934479552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6670999708019149, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6139926649549805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.775369484524504, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.38705918143455775, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25945686310789584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39698823955484075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.419134947740535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05244256530665428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33348142967694216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8371389202270167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6119565079879763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6193276811535368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0712378141402095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03240958976403131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.046691307751511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.236223767776621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6791597424750153, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8498120984762351, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.259692496849719, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20972039374984736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9209320158219333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.2349458928689283, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.775369484524504, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0861809425278568, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25945686310789584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39698823955484075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9306247268737335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8590741020200141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33348142967694216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9060597315403041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6119565079879763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2772040034281631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.200913857898374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03240958976403131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22446917834810992, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.236223767776621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2605910083077387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0181983125188205, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.259692496849719, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.019932189934479552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.39781665889844764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6374524417281133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.775369484524504, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6514527626624282, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25945686310789584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39698823955484075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.419134947740535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05244256530665428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33348142967694216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8371389202270167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6119565079879763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2772040034281631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.200913857898374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03240958976403131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22446917834810992, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.236223767776621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2605910083077387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8498120984762351, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.060564624483147, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.019932189934479552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9209320158219333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9527922758186311, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8495119961322113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0861809425278568, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2994221796401066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5059501952164647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5560736417109, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05244256530665428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33348142967694216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8371389202270167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6119565079879763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5604331938532501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8330960470479596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2966878753405404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9284547514532844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.450313853173209, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4759092453992726, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8498120984762351, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.066984245779641, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8500045216408757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9209320158219333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5005431506847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.775369484524504, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4472972342143883, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2994221796401066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5059501952164647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.314966633155686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05244256530665428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33348142967694216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8371389202270167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6119565079879763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2772040034281631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4650484783742328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03240958976403131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9284547514532844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.790138091868864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2605910083077387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8498120984762351, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4879718926232324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8500045216408757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9209320158219333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6139926649549805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.775369484524504, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7364724472432296, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25945686310789584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6645386233425528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.419134947740535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05244256530665428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5595391071011924, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8371389202270167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9447798175901374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2772040034281631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4114272585737369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03240958976403131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22446917834810992, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -6.2729888484294545, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8648356091637162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4429580629750995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4944713297804877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.019932189934479552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9209320158219333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6139926649549805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.775369484524504, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.61909241961596, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25945686310789584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39698823955484075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.419134947740535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1391722827217883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33348142967694216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8371389202270167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.965870499864899, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2772040034281631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.200913857898374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6289964318051154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6600253509905527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.236223767776621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2605910083077387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8498120984762351, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9371418293462723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.019932189934479552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6870871908772411, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.357161342129118, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.775369484524504, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9428062598942524, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5877096293911499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13348476718313718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6700057537524513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26111416679141547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.671994131445056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21755409178146812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8770472783307925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2390535417743696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7873323882531782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9363044982509233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3372750021008779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5664025869517876, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4716329366129892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9102554453234112, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.130849677937956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9028448265018914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5691700307951484, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1486388905210732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8089140477918122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.899344817511097, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6456871626942463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13348476718313718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6700057537524513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26111416679141547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8357729045965265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21755409178146812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8770472783307925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5684354618141749, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7873323882531782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9297945829142749, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3372750021008779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1109578268172808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4716329366129892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3566578271397738, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.130849677937956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9028448265018914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5691700307951484, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1486388905210732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8089140477918122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.899344817511097, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.065913088645639, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.015603055315106251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1149374311282214, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26111416679141547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.671994131445056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5981184829555188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6503355777896836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05137159338596563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7873323882531782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32229034073429563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3372750021008779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7394140108792964, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5045435347988256, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9102554453234112, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6247106519115073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9028448265018914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7450596214660944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1486388905210732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8089140477918122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2239960629388117, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.065913088645639, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.015603055315106251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6700057537524513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26111416679141547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.671994131445056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0803398714184903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6503355777896836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2390535417743696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7873323882531782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32229034073429563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6744569420389905, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7394140108792964, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4716329366129892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9102554453234112, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.42366998522371774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9028448265018914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.28040058861579364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1486388905210732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8089140477918122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2239960629388117, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4606604969508983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0398813237877373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7944486112812181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26111416679141547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3364424391558611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0803398714184903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49161044988039904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05137159338596563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7873323882531782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32229034073429563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3372750021008779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9104711706829598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4716329366129892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9102554453234112, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.130849677937956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3213039331147616, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5691700307951484, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1486388905210732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8089140477918122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.899344817511097, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.679983205315203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12139894736236645, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1149374311282214, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26111416679141547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6406815365522459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0803398714184903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6503355777896836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05137159338596563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7873323882531782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32229034073429563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3372750021008779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2035442411639468, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4716329366129892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09939295234132228, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.42366998522371774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.063203586774443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7450596214660944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1486388905210732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1237879399112782, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2239960629388117, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0778574258245122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.327532964347556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6700057537524513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3438757126082838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.671994131445056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21755409178146812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005909356349941497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7832551485326695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2817521747255509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9363044982509233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3372750021008779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5664025869517876, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4716329366129892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9102554453234112, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.130849677937956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9028448265018914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5691700307951484, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1486388905210732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.220832042392018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.899344817511097, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9663445159104558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23549425977615943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11500698157245126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.845076499158175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8004861138659978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.168797533036929, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9006964276884171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21431820856531947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20769141412661646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0713059511593224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3922928232856414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.590570122636487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5021242834201783, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.02858113315832, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22897343685072796, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6848912659308024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1444682493368323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4279732529049336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.253288773280598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6307229005170495, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.666496185843699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3065560752138781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11500698157245126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5986913073160028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.173738437380611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5815408128410278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0374867881174543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6117051112481564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7201476891484737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1457125500189498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9697259793331316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.590570122636487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34657549463757775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.02858113315832, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.164886162978797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3925309538443942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.31979251786616536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7914962977449722, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.168250018839248, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7640496488031596, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9663445159104558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36023856399419607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11500698157245126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.845076499158175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8004861138659978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.099262924119351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1200433930162812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21431820856531947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20769141412661646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28027745803128623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3922928232856414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.590570122636487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5021242834201783, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7430607831355784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22897343685072796, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39672837898368035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7422209175284301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4279732529049336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3862107310241636, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6307229005170495, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17548955759693863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23549425977615943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11500698157245126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.845076499158175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8004861138659978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.655311620818347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4752950439332322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12140548995834574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41988688788618606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28027745803128623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3922928232856414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.590570122636487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5021242834201783, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7430607831355784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22897343685072796, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9903931745891936, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1444682493368323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4279732529049336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.253288773280598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6307229005170495, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9663445159104558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23549425977615943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11500698157245126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9241180690606248, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.173738437380611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5815408128410278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9006964276884171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21431820856531947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1748147339293022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0713059511593224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9697259793331316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.590570122636487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17724362660162568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.02858113315832, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22897343685072796, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.010780791891749963, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6283792781834711, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4279732529049336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.253288773280598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6307229005170495, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.824397348438112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10708226412662161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11500698157245126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4080855030319928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8004861138659978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8374818697847056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21431820856531947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14059395231977684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9972124542744065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9697259793331316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.590570122636487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5021242834201783, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.02858113315832, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.164886162978797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19584938623649834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8665817556438601, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7914962977449722, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.88912049640156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7640496488031596, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9663445159104558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9307649405735179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11500698157245126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4526119585576467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8004861138659978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.168797533036929, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2541590545691919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21431820856531947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20769141412661646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.770933281116173, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7722790560322449, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.590570122636487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9021475825884016, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.02858113315832, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9515014574396337, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6848912659308024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1444682493368323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1983376912709716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.253288773280598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11286789698526001, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.824397348438112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23549425977615943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1482571834594888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.845076499158175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.173738437380611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.168797533036929, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2557593855296643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.043552797096177986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20769141412661646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9972124542744065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9697259793331316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.590570122636487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.010429982027659823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.02858113315832, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22897343685072796, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3925309538443942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5843485708943117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4279732529049336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9337117457734383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7640496488031596, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9663445159104558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23549425977615943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11500698157245126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.219270597679852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13118647538305706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.168797533036929, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9006964276884171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20533986499483273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1635067763456635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28027745803128623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3922928232856414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.590570122636487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5021242834201783, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7430607831355784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8447307940953956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2688980512412271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1444682493368323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4279732529049336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.253288773280598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6307229005170495, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02067820797836828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23549425977615943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27217851478969135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.845076499158175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8004861138659978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.168797533036929, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9006964276884171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37877365039381417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20769141412661646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5572518753410092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3922928232856414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.590570122636487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18364758207359122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7430607831355784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.003609874806608737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9903931745891936, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1444682493368323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.136279030597143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.253288773280598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6307229005170495, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4499008660187758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9360674448286856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.975579843054731, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3316123136271163, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6495409224379793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9571270362536775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27964702838625977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15834938614822158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.937743058249402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.010994355187932, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.709123467963549, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38257252605735226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9908459214310679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8864101147252061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18553624935948254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4691093678830565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4502900569091515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6463699876430864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7273018003851357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.315364566364227, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.153309537907935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8249585960414239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.62446512036935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10033619914939637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5854104971426725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14573284323062125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22416836049665378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5488807186999113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4163161372420592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8519462498200228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5459987825962345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5494715820751359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.089266039162786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3715036996579313, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9321858707559239, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9588300283372464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2703898646832145, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7216510022809953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6900318545166098, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8268076240659776, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5513136311481532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8249585960414239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.62446512036935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2305508728790494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5854104971426725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1982394046531386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1446619286636659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5488807186999113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4163161372420592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8519462498200228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3626086301644103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5494715820751359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.089266039162786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.618715155468291, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7048885082653837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9588300283372464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5965699251016358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21269110149552883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4910644067469492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8051349087366653, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4499008660187758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9360674448286856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.054860064486217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06400701600478079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9050262147665498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.791829607886656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27964702838625977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2920556918847219, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7613457838643396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6511658541809369, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1366632991483099, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43374060870713343, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9908459214310679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8864101147252061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18553624935948254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6580530334524947, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6118078520757437, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6463699876430864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7273018003851357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.315364566364227, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.153309537907935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8249585960414239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.62446512036935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06400701600478079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8930852676050371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14573284323062125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22416836049665378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5488807186999113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1722008020500074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9133604764650419, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.994433588883619, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43229769154320064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5521394670126782, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8254071176046271, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.186007593960002, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.04733770442616, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2703898646832145, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9938020414001865, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9600513381041957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8051349087366653, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5513136311481532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8101987394139877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.62446512036935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.025977386617061976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6495409224379793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9571270362536775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0033272852177866352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0302379450169743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.937743058249402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8519462498200228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5459987825962345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7154489229751658, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.089266039162786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8864101147252061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.186007593960002, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.832215348578408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5965699251016358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5593485325622751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6900318545166098, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.010838891135215, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5513136311481532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9360674448286856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3240575563000863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3316123136271163, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7376727359983309, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5997214132700506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27964702838625977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.893661340600813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.937743058249402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8519462498200228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.709123467963549, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5494715820751359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.089266039162786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8864101147252061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.186007593960002, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5890780872105998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4502900569091515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6463699876430864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7273018003851357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8051349087366653, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4174490443918137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8249585960414239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.62446512036935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06400701600478079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.751913754257298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9571270362536775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17798552628154352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15834938614822158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4555441745015312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8519462498200228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.709123467963549, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6596914472597923, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9908459214310679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8864101147252061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.186007593960002, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9358102411653416, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4502900569091515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5593485325622751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7273018003851357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8051349087366653, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.469783348005218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.781840770898017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.34855657205812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06400701600478079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5854104971426725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14573284323062125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22416836049665378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4194170659242164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1722008020500074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43359030711607066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.751855268901691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08563756009896911, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.089266039162786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3715036996579313, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9321858707559239, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1575842784938668, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2703898646832145, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9880138386234898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9600513381041957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8051349087366653, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2395215965904613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.704938955674704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.975579843054731, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3316123136271163, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6495409224379793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9571270362536775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27964702838625977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8493012912049581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.937743058249402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.010994355187932, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.709123467963549, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38257252605735226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9053106358072125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5197706890679163, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18553624935948254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2864617098597613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4502900569091515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6463699876430864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7273018003851357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.958175669896255, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4604128418615274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.542008345700962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.62446512036935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06400701600478079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5854104971426725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15436919840902918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27964702838625977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7986459760558895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4163161372420592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8519462498200228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5459987825962345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6731246484786829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0299851245169633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.514751558687612, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.186007593960002, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9588300283372464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5965699251016358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9277506213940077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4910644067469492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8051349087366653, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4499008660187758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5956861441707448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9650740454776447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06400701600478079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4473932183442805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14573284323062125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.845739590526107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4194170659242164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1339550468436461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.010994355187932, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.751855268901691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0427061925351098, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.089266039162786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7481523147451448, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18553624935948254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4691093678830565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4502900569091515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9880138386234898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9600513381041957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.315364566364227, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5513136311481532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.02735467882917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.62446512036935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06400701600478079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5854104971426725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15436919840902918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27964702838625977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5488807186999113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0474588579954616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23805523478303248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5459987825962345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5494715820751359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8038930425386883, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5874468224002214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.186007593960002, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9588300283372464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5965699251016358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5593485325622751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6900318545166098, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6887200996648404, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15044440478171106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8249585960414239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.975579843054731, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3316123136271163, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6495409224379793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9571270362536775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27964702838625977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15834938614822158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4163161372420592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.010994355187932, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.745927304364037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38257252605735226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.089266039162786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8864101147252061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8691861004225387, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4691093678830565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5965699251016358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9880138386234898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4910644067469492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.315364566364227, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.825801604109629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16664610683643266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.899988469064135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17993003540028402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02481607148034498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6001204695422966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4874795228861053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19112823192429373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6890939862619821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2775873642972072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45337318247041103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.541570056414331, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2605910083077387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8864101147252061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.259692496849719, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4521383144260966, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26810500533434034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7226234366601652, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18639900359825767, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.825801604109629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16664610683643266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1401748835803849, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17993003540028402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4344378403632789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6001204695422966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4874795228861053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19112823192429373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6890939862619821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2775873642972072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45337318247041103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.541570056414331, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2605910083077387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8864101147252061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6074471835336994, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0562955580845514, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26810500533434034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7226234366601652, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18639900359825767, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.825801604109629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24758513287760378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.899988469064135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20387071867000534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02481607148034498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6001204695422966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7197180883429413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0690849681082266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6890939862619821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7965016239860891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45337318247041103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.541570056414331, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2605910083077387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8775647314132478, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.259692496849719, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4521383144260966, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26810500533434034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.203199607088863, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18639900359825767, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.825801604109629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16664610683643266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.899988469064135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17993003540028402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02481607148034498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3528793199086708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4874795228861053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19112823192429373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6890939862619821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2775873642972072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4455339351512335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.541570056414331, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2605910083077387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.621895438577838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.259692496849719, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4521383144260966, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26810500533434034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0005981868728497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18639900359825767, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.825801604109629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2174971112093037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.899988469064135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17993003540028402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02481607148034498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6001204695422966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5030165445304764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19112823192429373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9515225892172827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2775873642972072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45337318247041103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.541570056414331, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6092290158165447, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8864101147252061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.259692496849719, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.28186444103402936, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5752648822937771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7226234366601652, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32104488335806664, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.825801604109629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7048426279077588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.513968178708158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17993003540028402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02481607148034498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8869588649788455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6972065119370956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.034223014696372206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1199294381235922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2775873642972072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45337318247041103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.079956704681178, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2605910083077387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0400822974271653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.259692496849719, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4521383144260966, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26810500533434034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7226234366601652, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18639900359825767, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4226128812450534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16664610683643266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.899988469064135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17993003540028402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02481607148034498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6001204695422966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4874795228861053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19112823192429373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44825078255833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6892174883145934, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45337318247041103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.541570056414331, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2605910083077387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7009652783567974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.259692496849719, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4521383144260966, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21433091913682847, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.091636025015436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.840750257563738, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.825801604109629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16664610683643266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.899988469064135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17993003540028402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02481607148034498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7466498606715138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4874795228861053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19112823192429373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6890939862619821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2775873642972072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45337318247041103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.541570056414331, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3826879345162029, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8864101147252061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.259692496849719, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4521383144260966, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.333412032997511, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19192211340008014, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6997330330581576, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.64363707582108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9360674448286856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.637975723762719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.521325040095506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1983862535140832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2689520971214678, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27964702838625977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5501892572243188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.063858007178105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4931819600730294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6814373066124046, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.228948924052273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7035967420684738, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6917801432415196, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18553624935948254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03736220684362518, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6653384850958504, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6463699876430864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7273018003851357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.315364566364227, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3343351681344564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9360674448286856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.327029513423958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.521325040095506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1983862535140832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2689520971214678, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18191849397196708, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5746580445310878, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8457579502899273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4931819600730294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6814373066124046, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.228948924052273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.347199306881902, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6917801432415196, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18553624935948254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.001419510633980943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9477866956254847, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6463699876430864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7273018003851357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.315364566364227, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.64363707582108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7526792256040682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9295340541739275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0710950044325687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1983862535140832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8993118237198269, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27964702838625977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9991309869241409, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.063858007178105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8909774896203759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1366632991483099, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.55229152033039, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2514959057751964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7712099628853214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18553624935948254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03736220684362518, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6118078520757437, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6463699876430864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7273018003851357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.382054482867706, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.934174446378897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4435466685658715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6603744915326353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16755807367284134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3274759760784578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7024742077881565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7544999565182122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5725207527498547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5062583372869716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8871985336375294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5796013620652776, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0509718493086848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3963115705692489, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8199066806249322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4276733252933385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8716416612414664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22385672376544763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6164721251267333, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3751606646639059, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7483968324006025, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9638098165561524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4435466685658715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6603744915326353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16755807367284134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39152833505807216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5696319317649698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7544999565182122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.112556429841374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8374558844189828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.250544992703209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3805246275007377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0509718493086848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3963115705692489, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20954200056474892, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4874698221309126, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4007057775829788, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22385672376544763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16350372183038786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3751606646639059, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7483968324006025, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1063758127500052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4435466685658715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6603744915326353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16755807367284134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3225135198828625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.424638464289302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7544999565182122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7176604731352538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5062583372869716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8871985336375294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5796013620652776, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0509718493086848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8549335145577163, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8199066806249322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4276733252933385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4007057775829788, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22385672376544763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7721131233244853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3751606646639059, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7483968324006025, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9638098165561524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4435466685658715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6603744915326353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1875332766384812, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6194844399318507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.424638464289302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7544999565182122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6892945618281192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5062583372869716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8871985336375294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.290666856193742, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8158497104890042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3963115705692489, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8199066806249322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4276733252933385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4007057775829788, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18009959400208544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16350372183038786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7179122051222472, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7483968324006025, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9638098165561524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4435466685658715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6603744915326353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16755807367284134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3274759760784578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.424638464289302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7544999565182122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.112556429841374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5062583372869716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8871985336375294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4718140748791466, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0509718493086848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3963115705692489, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23589119750334653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0840405043197672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1161990895424099, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22385672376544763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11174464716961308, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3751606646639059, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7483968324006025, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9638098165561524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4435466685658715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09763972682688804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15904607782111616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3274759760784578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.424638464289302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7544999565182122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.112556429841374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5062583372869716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8871985336375294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5796013620652776, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0509718493086848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.820571087019159, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8199066806249322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4276733252933385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.803064564443682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22385672376544763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16350372183038786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.536323993532546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7483968324006025, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9638098165561524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4435466685658715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6603744915326353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16755807367284134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3274759760784578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.424638464289302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7544999565182122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3157624874218732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4064509964716128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9664124968940928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.567616257157737, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0509718493086848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9353004246526772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8199066806249322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4276733252933385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.626569633244042, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22385672376544763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16350372183038786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3751606646639059, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5962345986012574, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.83382640925004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.761785648416355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8762099346359613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7908821333333286, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3274759760784578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32297545907280534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0892898012798452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.112556429841374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5062583372869716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.783591544941507, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8943727202676302, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0509718493086848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3963115705692489, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41547626394968473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4276733252933385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3297320765543841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22385672376544763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16350372183038786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7257313392818171, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7483968324006025, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9638098165561524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4435466685658715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6603744915326353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16755807367284134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3274759760784578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5472126850596661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0580378165761134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.112556429841374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4696583279059907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8871985336375294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5796013620652776, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0509718493086848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3963115705692489, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2886932142290624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4276733252933385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4007057775829788, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22385672376544763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16350372183038786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3422731539609999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0701084319628462, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6923258148493034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4435466685658715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7027629528873874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06102498335274137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5633312570166515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.424638464289302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3197333862463316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.112556429841374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5062583372869716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09572117528234103, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5796013620652776, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9173652170017106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3963115705692489, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8199066806249322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4276733252933385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5788072225787603, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5554316618043293, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16350372183038786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23313225426926892, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7483968324006025, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0589867627558849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7033738680152009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6603744915326353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16755807367284134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3274759760784578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.424638464289302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7544999565182122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7020226291931326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7971554875903175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8871985336375294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5796013620652776, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0509718493086848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3963115705692489, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8199066806249322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.615720482255962, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8813871339362525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22385672376544763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31450866696490176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3751606646639059, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7483968324006025, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9638098165561524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4435466685658715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6603744915326353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16755807367284134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13017770901575315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.424638464289302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0433504871272905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.112556429841374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7905157415133997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8871985336375294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5796013620652776, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0509718493086848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2504462976274393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8199066806249322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4276733252933385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8505466044151995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22385672376544763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0944873227507102, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3751606646639059, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7483968324006025, enabled: true}
species:
  - id: 87
    best_fitness: 3.821668402406293
    last_improved: 97
    created: 60
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10099]
    representative:
      id: 9906
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.14053224744179557, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3005084719393967, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.910924678949372, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.04931252137948716, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.4736128436983489, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8194451768634305, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6766920383203148, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.9751803492100501, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.5062583372869716, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.2038701232389597, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8762795262560955, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.1786193443738484, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3284858089806566, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7008101762993653, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.802791783238263, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.44567316522880296, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.07219057725563699, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6511565940736204, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.3371307399577974, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.7267557414681485, enabled: true}
  - id: 112
    best_fitness: 4.090848842180658
    last_improved: 88
    created: 76
    members: [10009, 10010, 10011, 10012, 10014, 10015, 10016, 10017]
    representative:
      id: 9915
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.3068831234788245, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.493165347576132, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.5352916860785766, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6466499997483133, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1929759649819427, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0242695162168185, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.994933844852602, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.41170127976971505, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1849813201694077, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.20299708997565935, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0438464280469715, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8363399158884188, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0297736139014646, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9494905309632685, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7160142233137262, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8827595542960258, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.861077342722373, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.820813743178002, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.335390676092523, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.4502393864775562, enabled: true}
  - id: 118
    best_fitness: 8.337965316349973
    last_improved: 80
    created: 80
    members: [10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031]
    representative:
      id: 9935
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6643462848545769, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9692538266906736, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.3332335294617685, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.17993003540028402, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.222931711679949, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4582405339510386, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.010757626819172472, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.0799346516837558, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6791385967522638, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.43564140175672184, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6903360631567557, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.503442630862727, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.2649819226060861, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6013560249726576, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.7342838824047877, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6821150545253856, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.1868950439614776, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8073581962067206, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1835531176672784, enabled: true}
  - id: 130
    best_fitness: 4.337965316743355
    last_improved: 91
    created: 89
    members: [10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045]
    representative:
      id: 9941
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3367258766609431, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9074060293759141, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7493804683599337, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.05244256530665428, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6739870765550806, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8371389202270167, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.6119565079879763, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6554583929818067, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4158494590244806, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2966878753405404, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3287420979527332, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -5.236223767776621, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2605910083077387, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8498120984762351, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.8170154914329906, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8500045216408757, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9209320158219333, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.5005431506847, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.775369484524504, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7364724472432296, enabled: true}
  - id: 132
    best_fitness: 1.6898265817498626
    last_improved: 98
    created: 90
    members: [10046, 10047, 10048, 10049, 10050, 10051, 10052]
    representative:
      id: 9949
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5877096293911499, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.582869211563446, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.1149374311282214, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.13568072230157777, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.671994131445056, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.21755409178146812, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8770472783307925, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.05137159338596563, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5534063659045585, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7835029092633699, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.011254937370433205, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.40651015714126637, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.571062631592772, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0849500413391615, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.130849677937956, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9028448265018914, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.1253285014433536, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.1486388905210732, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.706589344450287, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0183636770948552, enabled: true}
  - id: 133
    best_fitness: 2.3688172073827714
    last_improved: 96
    created: 91
    members: [10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062]
    representative:
      id: 9962
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.9663445159104558, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.23549425977615943, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2919612545763453, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.845076499158175, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1047809963316528, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.168797533036929, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9006964276884171, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.16282134887116884, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.20769141412661646, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0713059511593224, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.04183033384180229, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.590570122636487, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0855919980029596, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -4.02858113315832, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.22897343685072796, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6848912659308024, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.18866859847561246, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.469989913798566, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.3867670124695506, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6307229005170495, enabled: true}
  - id: 134
    best_fitness: 7.443271181341223
    last_improved: 99
    created: 91
    members: [10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10073, 10074, 10075, 10076]
    representative:
      id: 9966
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.4503569904569535, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7697029377814959, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.62446512036935, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.06400701600478079, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5854104971426725, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.04518492161112797, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8722361647488259, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8530061828262401, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4163161372420592, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8519462498200228, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.3626086301644103, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5494715820751359, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2287767458680379, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.0742124639751305, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8691861004225387, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9588300283372464, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5965699251016358, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9880138386234898, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4910644067469492, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.8051349087366653, enabled: true}
  - id: 138
    best_fitness: 1.6898265817498626
    last_improved: 97
    created: 95
    members: [10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084]
    representative:
      id: 9978
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.825801604109629, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.24758513287760378, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.899988469064135, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.17993003540028402, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.02481607148034498, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.6001204695422966, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4874795228861053, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.19112823192429373, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6890939862619821, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2775873642972072, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.45337318247041103, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.541570056414331, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2605910083077387, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0400822974271653, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.259692496849719, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4521383144260966, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.26810500533434034, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.883193617477927, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.7226234366601652, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.18639900359825767, enabled: true}
  - id: 139
    best_fitness: 5.120528509989775
    last_improved: 97
    created: 95
    members: [10063, 10072, 10085, 10086, 10087]
    representative:
      id: 9987
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.4499008660187758, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9360674448286856, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.48265796327443344, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.06400701600478079, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1983862535140832, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.791829607886656, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.3138863849145572, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.0710449099535932, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2157737926640142, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6511658541809369, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.1366632991483099, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.43374060870713343, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.155155190356181, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.048314398533957026, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5494458232674807, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.39373911380914745, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.33864180324665183, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4428819615573901, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.7273018003851357, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.315364566364227, enabled: true}
  - id: 142
    best_fitness: 0.8300774728973782
    last_improved: 99
    created: 99
    members: [10098]
    representative:
      id: 9909
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9638098165561524, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4435466685658715, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6603744915326353, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.16755807367284134, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3274759760784578, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.424638464289302, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7544999565182122, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.112556429841374, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.5062583372869716, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.8871985336375294, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.5796013620652776, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.0509718493086848, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3963115705692489, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8199066806249322, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.4276733252933385, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.4007057775829788, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.22385672376544763, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.16350372183038786, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.3751606646639059, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7483968324006025, enabled: true}
  - id: 143
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10013]
    representative:
      id: 10013
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7132726069296746, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.953118473863881, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2666189599512523, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.21777709896306308, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1929759649819427, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.1105553219839191, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9366037774728647, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.64647579207084, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.571555998221826, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0383405794448035, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7019405420522182, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.44047118288266734, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.1611755396472816, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.9217247390445982, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6728922381244753, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5734838545407058, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.861077342722373, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.820813743178002, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.335390676092523, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5828781101191872, enabled: true}
champion:
  fitness: 8.337965316349973
  generation: 20
  genome:
    id: 2027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6249305726956673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4824303187614071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1444329737606519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10213252489292568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5995342035306748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2980048129135575, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4383675963163721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.37979887920003885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9432032559568606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34466153383057674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.049488412663673736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9633490355209289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22853856543305678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3404719480707028, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.489159965624839, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2107194824230356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8826789642466208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4177155915034531, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.541969304744452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0292354039152212, enabled: true}
history:
  - [0, 2.8582162997685368, 0.040227187875979516, 0.3035229051360409, 0, 52, 4, 6, 20, 0]
  - [1, 2.8582162997685368, 0.09995788332470384, 0.37084027843872686, 0, 106, 5, 6, 20, 0]
  - [2, 2.8582162997685368, 0.25024369600879226, 0.5214100998876123, 0, 200, 3, 6, 20, 0]
  - [3, 2.8582162997685368, 0.3607186022196679, 0.5460338606453267, 0, 300, 6, 6, 20, 0]
  - [4, 2.8582162997685368, 0.3251461022335685, 0.5345551916113745, 0, 400, 6, 6, 20, 0]
  - [5, 2.8582162997685368, 0.3660231310563683, 0.5816614639857327, 0, 526, 8, 6, 20, 0]
  - [6, 2.8582162997685368, 0.5989974772409316, 0.6680375811931157, 0, 600, 5, 6, 20, 0]
  - [7, 2.8582162997685368, 0.5745763354911975, 0.7174637431598432, 0, 700, 7, 6, 20, 0]
  - [8, 2.8582162997685368, 0.6430662885807549, 0.7215599438124009, 0, 825, 8, 6, 20, 0]
  - [9, 2.8582162997685368, 0.7811074207708352, 0.71860939509872, 0, 945, 7, 6, 20, 0]
  - [10, 4.21920762791977, 0.7310519328018547, 0.8491652627193306, 0, 1053, 7, 6, 20, 0]
  - [11, 4.21920762791977, 0.7443534783457634, 0.8459519204663956, 0, 1122, 9, 6, 20, 0]
  - [12, 4.488987997826804, 0.7333696065947782, 0.9340056782433783, 0, 1290, 7, 6, 20, 0]
  - [13, 5.304032435742228, 0.8995772005180583, 1.1224898909397074, 0, 1304, 9, 6, 20, 0]
  - [14, 6.357663508147459, 0.7674986197696586, 1.1355424419129434, 0, 1434, 9, 6, 20, 0]
  - [15, 6.357663508147459, 0.6549306214626428, 1.0678757382055788, 0, 1531, 9, 6, 20, 0]
  - [16, 6.357663508147459, 0.8095185934658707, 1.090272915077969, 0, 1626, 8, 6, 20, 0]
  - [17, 6.357663508147459, 0.9019467414935569, 1.2820605436012469, 0, 1717, 9, 6, 20, 0]
  - [18, 6.357663508147459, 0.7439787406675832, 1.1133134764755628, 0, 1832, 12, 6, 20, 0]
  - [19, 6.357663508147459, 0.881245625378267, 1.2008018464522436, 0, 1951, 9, 6, 20, 0]
  - [20, 8.337965316349973, 0.8387781475427072, 1.4725820131143597, 0, 2027, 8, 6, 20, 0]
  - [21, 8.337965316349973, 0.7782620599389871, 1.4279637739570135, 0, 2122, 9, 6, 20, 0]
  - [22, 8.337965316349973, 0.8035515501548244, 1.2756497480855964, 0, 2218, 9, 6, 20, 0]
  - [23, 8.337965316349973, 0.9587613675150086, 1.2788603026646208, 0, 2313, 9, 6, 20, 0]
  - [24, 8.337965316349973, 0.9377040543666649, 1.2704926630613105, 0, 2412, 8, 6, 20, 0]
  - [25, 8.337965316349973, 0.7961785972462778, 1.2820857120060793, 0, 2519, 9, 6, 20.01, 0.01]
  - [26, 8.337965316349973, 0.8759105401614053, 1.3080251132318146, 0, 2616, 9, 6, 20, 0]
  - [27, 6.357663508147459, 0.7169595692463574, 1.0566074870123614, 0, 2715, 8, 6, 20, 0]
  - [28, 6.357663508147459, 0.7876813839583519, 1.1123412917345616, 0, 2843, 5, 6, 20, 0]
  - [29, 6.357663508147459, 0.7303333516884141, 0.9333389243969511, 0, 2919, 3, 6, 20, 0]
  - [30, 6.357663508147459, 0.7405049841757532, 1.011031427162482, 0, 3030, 3, 6, 20, 0]
  - [31, 6.357663508147459, 0.7789866867347466, 1.0730473427525016, 0, 3134, 4, 6, 20, 0]
  - [32, 6.357663508147459, 0.5564504719178863, 0.9430282230504826, 0, 3215, 5, 6, 20, 0]
  - [33, 6.357663508147459, 0.6375879607671506, 1.0017910854285261, 0, 3312, 6, 6, 20, 0]
  - [34, 6.357663508147459, 0.6794094562751692, 1.025261240517991, 0, 3427, 4, 6, 20, 0]
  - [35, 6.357663508147459, 0.7503546289795568, 1.0047399508194081, 0, 3527, 6, 6, 20, 0]
  - [36, 6.357663508147459, 0.7823998545065143, 0.9729204516449667, 0, 3600, 5, 6, 20, 0]
  - [37, 6.357663508147459, 0.6176486122532382, 0.8831280793286301, 0, 3700, 5, 6, 20, 0]
  - [38, 6.357663508147459, 0.5774514845613627, 0.8923140373653009, 0, 3800, 6, 6, 20, 0]
  - [39, 6.357663508147459, 0.8075591146501232, 0.931597739869417, 0, 3900, 6, 6, 20, 0]
  - [40, 6.357663508147459, 0.6759344542946261, 0.8774580364274425, 0, 4000, 7, 6, 20, 0]
  - [41, 6.357663508147459, 0.832475662721459, 0.9600736848270375, 0, 4100, 8, 6, 20, 0]
  - [42, 6.357663508147459, 0.7644070471135694, 1.048859161402745, 0, 4200, 11, 6, 20, 0]
  - [43, 6.357663508147459, 0.8577334923406673, 1.0424875885590348, 0, 4300, 9, 6, 20, 0]
  - [44, 6.357663508147459, 0.6721019130263892, 0.9525646615032727, 0, 4400, 13, 6, 20, 0]
  - [45, 6.357663508147459, 0.6949335486492856, 0.951309425012187, 0, 4500, 9, 6, 20, 0]
  - [46, 6.357663508147459, 0.6733873159285809, 0.939262800301141, 0, 4600, 11, 6, 20, 0]
  - [47, 6.357663508147459, 0.7576029685882921, 0.9753476229175851, 0, 4700, 9, 6, 20, 0]
  - [48, 6.357663508147459, 0.7248080800188839, 0.9666654935357922, 0, 4800, 10, 6, 20, 0]
  - [49, 6.357663508147459, 0.6616059209789279, 0.9441152963545415, 0, 4900, 9, 6, 20, 0]
  - [50, 6.357663508147459, 0.6777017206967346, 0.9573411556404833, 0, 5000, 10, 6, 20, 0]
  - [51, 3.7779625643395987, 0.7870555204990337, 0.7682087031984869, 0, 5131, 8, 6, 20, 0]
  - [52, 3.7779625643395987, 0.5932339250001033, 0.757930863696984, 0, 5200, 7, 6, 20, 0]
  - [53, 3.7779625643395987, 0.791807718867434, 0.8206147237817868, 0, 5300, 8, 6, 20, 0]
  - [54, 3.7779625643395987, 0.7160009002159898, 0.8269461411326947, 0, 5400, 6, 6, 20, 0]
  - [55, 3.7779625643395987, 0.7090894412683171, 0.7982524055089399, 0, 5500, 9, 6, 20, 0]
  - [56, 3.7779625643395987, 0.7622802175596857, 0.7441171793909509, 0, 5600, 8, 6, 20, 0]
  - [57, 3.956267600074616, 0.7417159341389609, 0.8046725697967114, 0, 5714, 8, 6, 20, 0]
  - [58, 3.956267600074616, 0.5787477197445846, 0.718511414523807, 0, 5800, 7, 6, 20, 0]
  - [59, 3.956267600074616, 0.46790946592508464, 0.6811383779672079, 0, 5900, 6, 6, 20, 0]
  - [60, 3.956267600074616, 0.5751403306681434, 0.7337874275307028, 0, 6000, 8, 6, 20, 0]
  - [61, 3.956267600074616, 0.5876887390473036, 0.7070540452012083, 0, 6100, 9, 6, 20, 0]
  - [62, 3.956267600074616, 0.5520088893863337, 0.7766566310984225, 0, 6225, 6, 6, 20, 0]
  - [63, 3.956267600074616, 0.6860246164592533, 0.7968149762641356, 0, 6300, 6, 6, 20, 0]
  - [64, 3.956267600074616, 0.7246707423938744, 0.8123521007181133, 0, 6400, 8, 6, 20, 0]
  - [65, 3.956267600074616, 0.6875665464313749, 0.8087346293490858, 0, 6500, 8, 6, 20, 0]
  - [66, 3.956267600074616, 0.6697150234118348, 0.7712881309082731, 0, 6600, 9, 6, 20, 0]
  - [67, 3.956267600074616, 0.6531270473190383, 0.7511190261555174, 0, 6700, 7, 6, 20, 0]
  - [68, 3.956267600074616, 0.6275087866757474, 0.7470969178752143, 0, 6800, 9, 6, 20, 0]
  - [69, 3.956267600074616, 0.7203293172677142, 0.8038539083355486, 0, 6960, 9, 6, 20, 0]
  - [70, 3.956267600074616, 0.7323426125685617, 0.8116229276755049, 0, 7022, 8, 6, 20, 0]
  - [71, 3.956267600074616, 0.6810654059110212, 0.81449122736982, 0, 7100, 9, 6, 20, 0]
  - [72, 3.956267600074616, 0.6501264855015038, 0.8072282853548884, 0, 7223, 11, 6, 20, 0]
  - [73, 8.337965316349973, 0.9217652290456669, 1.1237148021688386, 0, 7343, 9, 6, 20.01, 0.01]
  - [74, 8.337965316349973, 0.6674270085909347, 1.2214757087874963, 0, 7451, 8, 6, 20, 0]
  - [75, 8.337965316349973, 0.873358839137143, 1.2579004112842616, 0, 7500, 9, 6, 20, 0]
  - [76, 8.337965316349973, 0.835162430162835, 1.349210183562732, 0, 7600, 10, 6, 20.01, 0.01]
  - [77, 8.337965316349973, 0.801894420947533, 1.345513628878074, 0, 7700, 12, 6, 20, 0]
  - [78, 8.337965316349973, 0.8008673332741857, 1.3497636151907324, 0, 7800, 12, 6, 20, 0]
  - [79, 8.337965316349973, 0.7946358679510337, 1.3391822410537844, 0, 7900, 10, 6, 20, 0]
  - [80, 8.337965316349973, 1.0139473122335239, 1.44314105676522, 0, 8000, 11, 6, 20, 0]
  - [81, 8.337965316349973, 0.8956070933000514, 1.330913056101934, 0, 8183, 11, 6, 20, 0]
  - [82, 8.337965316349973, 0.6702280445172144, 1.3409889828313644, 0, 8282, 10, 6, 20, 0]
  - [83, 8.337965316349973, 0.8411403916564649, 1.4580797951511741, 0, 8388, 9, 6, 20, 0]
  - [84, 8.337965316349973, 0.9845412778393248, 1.5093540099318177, 0, 8485, 9, 6, 20, 0]
  - [85, 8.337965316349973, 0.7946921095762386, 1.3325251006301968, 0, 8582, 9, 6, 20, 0]
  - [86, 8.337965316349973, 0.9921679926633026, 1.4091177124402443, 0, 8685, 10, 6, 20, 0]
  - [87, 8.337965316349973, 0.7993738602659123, 1.33722081960071, 0, 8782, 9, 6, 20, 0]
  - [88, 8.337965316349973, 0.9795849602401324, 1.5693968891737344, 0, 8857, 10, 6, 20, 0]
  - [89, 8.337965316349973, 0.8133271340876997, 1.3465749757417278, 0, 8958, 10, 6, 20, 0]
  - [90, 8.337965316349973, 0.8880660618396515, 1.4870134770794805, 0, 9067, 8, 6, 20, 0]
  - [91, 8.337965316349973, 0.844443500428782, 1.3465514007884745, 0, 9135, 9, 6, 20, 0]
  - [92, 8.337965316349973, 0.7853254048221596, 1.1662934313702953, 0, 9240, 9, 6, 20.01, 0.01]
  - [93, 8.337965316349973, 0.6056952578965684, 1.0941266800923375, 0, 9331, 8, 6, 20, 0]
  - [94, 8.337965316349973, 0.7407008246391439, 1.2231660933001063, 0, 9427, 9, 6, 20, 0]
  - [95, 8.337965316349973, 0.7962136224700884, 1.1373365944543126, 0, 9529, 10, 6, 20, 0]
  - [96, 8.337965316349973, 0.7895353470632632, 1.2281627031468993, 0, 9619, 10, 6, 20, 0]
  - [97, 8.337965316349973, 0.7847432060528504, 1.3113456315677445, 0, 9721, 10, 6, 20, 0]
  - [98, 8.337965316349973, 0.6963640357520731, 1.1907585911495902, 0, 9819, 9, 6, 20, 0]
  - [99, 8.337965316349973, 0.7659092853731286, 1.38023166175069, 0, 9923, 10, 6, 20, 0]
# checksum c04bb5a7e8c96717
