taugait_checkpoint: 1
generation: 99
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

rng: 7827676191378374125 6183403087715956344 18253039167712033328 16306992255311573151 729235131311256554 14519407296374750343 4461273377927824315 10113386417371860624 75007336199864143 4539711384440424587 7432107508853990830 8589750408268599779 8044628083690196813 4887373955191336024 14898893118439835641 13675729691852954727 474546643210214454 1050994499126871257 17826473977731433087 10651385271001748742 11653276521141996340 5043968614609947747 4792481174433509926 1401760970387460183 16938235637381189540 412884380541577558 13308253523230118843 5268999379128919422 11868278735919772987 17687419655331002607 10874663615107645311 9196316334834689932 11391766944920433218 3479806426803920285 16253096360016414616 6633863302022782022 7096330902494197858 17237885413339741230 16972155507183971434 14600738974729246142 3118285864326552369 12895684770414059923 5402228047953967197 9268308475481788555 8487329013544274864 16920330459989862339 9983508818367116348 885276935592411947 193704758780060885 11060347261285502308 11497395225278672495 14102947283951819067 4747586088207631945 6000436247310433019 2909908153812953280 4621407522024592467 4169532347972580358 7919752427264684994 2932501289103138777 5273519171811559366 7225834766445389161 7320031543062385337 16274314740292498285 5763270724678425826 5342184621676024588 8930046702812719966 12075212443842008738 10145845395961369738 7851978395339140951 8529950239811020679 18402862451861757395 17051600447460003498 5013198779445138709 12343205138982530089 5419322376860966960 13218010300963018931 11254099347709836095 6655905031616858357 13060373066291852639 8078420381146063186 681547491499884908 15542006748428143580 11501335936195437648 5464358451613475697 3462937906687957195 3049593217526198510 5144273432916466842 11862489668517343085 17630352067319262242 4438498739559408721 16503062239581765339 16247765456255562735 8742132296210587802 4919693380842999180 5001869958913152141 1161661534394515636 10255686269441709433 17666636563711498812 16655488348900886742 2969660896515119127 10490745224093118060 16030287944929587964 10284258327780634015 3107451981650192487 1200926198428503145 4512290928915730956 9850022174462630537 16265931104853860486 15953517797100234133 12389166881434730947 11232636888811032790 4492493285636662553 4021468228628034715 12168044120395440036 14179766507946662228 13306119348584804392 9618463229496677107 990392711047368868 3253372582375193519 11796814556701174843 15987394083685686733 8881839666405505568 2546556488950746099 662966061935248063 6306452171259165971 11338833534486059474 11711432474964139686 15091517797949841829 7162304745559549249 14224275970029790810 10714998597131015660 15513644178186013620 3861834716047564292 18155846884711154214 749511615963106299 2082758778098816246 4213500132197210616 6074732473880153138 6701416474892799175 15373038691068314487 2188180372451143486 16395974399568956758 9118667024636208173 2069240105833085011 11755116172997592354 4448588829422062371 1753167591091067118 9853654700113346621 7109666815833343533 3165524582903133602 2464318522189416521 451121098309396290 563336064673102694 16941947881630165630 5219258108619424312 11745549921119430047 14506391935858281380 16470866856924241971 3495698398026198134 16611560447031310361 4961004472885177076 8920340406306468247 13642423511897514720 7178345790414224396 14322311288063493611 5809631310003614293 10490002027518905135 3233600158616293868 16349946813856878208 5354604175345930032 3785153574255994384 7783902704921808576 8654641954932136885 8218642667450519501 1936833767881004816 16039794854233661682 3328568617408482868 11542827571656145157 14795342471330485520 12187592785878197546 13123383669263745977 14007812228258855213 17968011266156183050 4261027061296723290 3590687495434241795 17686720332025809147 10946021510392268059 10478148480414361729 1096142361218621266 9945127523530490085 9392315447769750677 17830672336341717681 13451102468127731882 11870388491231931578 17933169180289241507 14911468518269617503 12290117670924737819 911995609783515590 2953418809827110734 3840555521814970271 9184955447011698544 14854470129878025955 8637108640689140131 15742413142078767667 8782791939881049170 16423759504544374477 17604357927399929274 5386515398491938945 655553510001586154 8291323024837196020 11698157778601697036 6321879852639542310 8198921793179689979 6146525231386567271 703562577199756005 5865846916038419595 18150007089636835382 7658524672592977732 9650619083244025070 16102332613926733157 1655296098119190113 395863937624413799 10000053943232161928 6677868073677752549 2824639652345058388 8708740941155752193 12098789213167269767 6447597387173266738 11737190614601356942 5071241529544442094 1278946082696583175 16314326600764952395 5799583101975831138 10062683404648728846 2677718012859294382 4984334232603618651 17547543060473987828 14484334656689015643 15257553765469738444 17040738369902687791 13542824183225702616 3665839530655305704 7008448148643899009 8955942104208541423 10046278253680529186 17873541232727150297 11814262267750546262 11292891617877299264 15181710002603479022 5998746841600751695 496559357455178584 14089976508201716243 17604629011625642530 6314704138751894185 17440151065247837973 695263319710388670 14148992313264619234 17218352995102194000 9923574549288283874 11637868700959316283 1775322667967033707 15789547899767335317 4838996369085939827 9495632153450514267 8250103401954401908 10161483014624997552 7166353398392004063 10524736185094301588 12726231325431379536 4799168649857351744 4087483262913425715 7007349817850806802 6041737111814978496 18176262450881951119 5836488310308809079 635922930425068254 5924359907009477619 15051553551988547918 1454842115484754870 13507707725644909431 14945399404955060392 3683314119764243007 11319790766389735859 4690183679437575751 17545723968019715647 7032309775337581405 2706487308238145495 6556717438483812744 6486089310323942115 9888879184619346591 15822450157658365365 3576531550851802479 18273970772547761399 13438504594863775601 16393638106841378541 4596331154979094768 16219981011861522457 9902974569640611743 12600273952201826820 7876535576798882453 14781850409868321952 15143943622493240856 3884299908967900436 6554208077202068527 153690546666822064 13788965327097235352 2203270316828829642 11919287181986803960 5315518341846501339 251971592003870208 4675162524056913426 5266625948134343296 135
next_genome_id: 10000
next_species_id: 170
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [4, 13, 28], [9, 8, 21], [10, 7, 23], [11, 6, 25], [12, 7, 27], [13, 7, 29]]
  splits: [[1, 7, 12], [2, 7, 10], [3, 8, 9], [4, 6, 11], [4, 7, 13]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2875511233099398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7415230413107305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02205779991858478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7036425204359529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.733174512049405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9402896421023756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3720498416179969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5900623933509989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.414711404825497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2259246521138245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.838880996638291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9762511056693455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.01816905625053966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7390452838731878, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4241068278183113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4910598302967615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3533057464866183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1675925100375504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39855843733148544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6060881851490102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898824754194669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.54049234682562, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2875511233099398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7714562668155225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1312109505347916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0191239772653549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12989065676532213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3162323113762235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.733174512049405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.796692853067856, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1743288752105905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9402896421023756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2098818267324647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8398690079861916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7516997622206847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5880493955656545, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.076609469376451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3533057464866183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9057956371160634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10907618844467293, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898824754194669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3596009203013364, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8398690079861916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3611558772664534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9427481805289017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3644857215941689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9864186099767056, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4862916770093644, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3533057464866183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.10277087159575, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9518001618327131, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1605705841836995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9672136388818784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6358078466464374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02079355242996858, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.503682571334661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4872898122452325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3432682704598986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9189393442900748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2371484808156459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.769624247079494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8377761076144989, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8477164920606297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9402896421023756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.507398872699338, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.388612688871095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3214528896546733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1439258782080675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5120671986759942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7808616301298268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7036425204359529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.733174512049405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7817502071139735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.414496551321116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5774966408756972, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11339602317331388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1550218239207535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9134989571832544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7036425204359529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6020546214604239, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.733174512049405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32043497684070643, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06759410731379709, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3654112307343106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3720498416179969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20719960761405387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1963699415349307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8424155727568508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0105760332193965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4910598302967615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3533057464866183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1675925100375504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1690675688049924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2975021800017645, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5051005254637243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.459535097375039, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.031702553545286366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7398852880705484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3073453987401735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5886357812991975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6265727721117568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.838564694213733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7273269467029118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7867958388717757, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1141670485803965, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.132237089934478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24256317640620625, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6693574928612902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8598993436731432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.954954199533281, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47779827138577957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1398900737180342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46730057121632373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3826969322252772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5779979721765329, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.560507711774979, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5841315976548539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6478862201263593, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1700899679810812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9871523058045035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9402896421023756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27059164126687163, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8268878504786671, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07557885625840188, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3258075606936472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4938917253510435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7007175974982159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9189393442900748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.02624887119184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.299760629273232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4787977071036988, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9574603674961921, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.498946640897455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16332562464773456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2224533521230487, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.388612688871095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.276726292971269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9134989571832544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7129408828954094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2656408536928156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.733174512049405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.484329039289402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3654112307343106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6586020732284883, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30558349256642914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7451415502737947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.549531820067286, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.824485395864786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4949184791418328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9923608959150949, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2907974544520716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6807597636056164, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3533057464866183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5627421205566523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4406651193299078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9518001618327131, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12634490938792303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4861602204078841, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2236927321455573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.031702553545286366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5433724551588307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5886357812991975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.159121558880117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4434711927780899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1141670485803965, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3477650059695754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.067496177837984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6693574928612902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24004887134124175, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.498946640897455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6891627479595831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09929510628681495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1883659747733422, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3826969322252772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07557885625840188, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5125768196672887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7007175974982159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5066550246391566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5544689085859509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12989065676532213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5841315976548539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8707215909173129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.242678353945439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0958144240036827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6789931003403575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2224533521230487, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24966298653569075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2250165488593926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9370547848997557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8129077654375738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5674406959469138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.271028640873063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12989065676532213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12006313634305316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4876118311464603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6467341357273935, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8707215909173129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8717408772509796, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9740592199159538, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1678198265508022, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0644896373107593, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3277488600059755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7270654551807282, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.368880876919068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6668346487741152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12989065676532213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1862018560908698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8377761076144989, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1743288752105905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0027443655754649, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3826969322252772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10941818011411164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.394114355190588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0669753293148752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.60079346641342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12989065676532213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5841315976548539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14434042269805603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8707215909173129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8244747656934679, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7262122107795398, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14409134975881002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5841078899561489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38428045246846665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8398690079861916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8484041448065565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5433724551588307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5886357812991975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4731863354111658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7595450715163695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6120891052038222, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9717532855557351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5616216220954446, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43174789629260335, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.954954199533281, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09415275961420821, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1398900737180342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46730057121632373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5195572319478883, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.388612688871095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.96098143863721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2929897798260766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.276726292971269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3672909256340783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2020503569446304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.163703779794445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7590635758078546, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8917561034857964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.733174512049405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7255306878245603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.561036884192828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898824754194669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.997514916310161, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.388612688871095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7308805632950925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3611558772664534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8772594041048656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3533057464866183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.733174512049405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3654112307343106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4879439219445899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3611558772664534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1498861148098759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6256812888032569, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8661347439859222, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4097128509702572, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9518001618327131, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898824754194669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0123356302692592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3277488600059755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10941818011411164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0752988495499478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4089828647859912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6026204028780544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13617223496794328, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02024150315848383, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.769624247079494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2200832541926507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.701638518050356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5506136003893886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09805369701022018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.590101350612878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2259065976646168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9770371344067768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5585674174910136, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17932989825510692, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.310867636289309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9518001618327131, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12634490938792303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898824754194669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10941818011411164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9377717277325704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3286359999794768, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3533057464866183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9518001618327131, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.306960619954442, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29964607978310176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1963699415349307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8468425267389028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9521417262049952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6962345219969863, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3533057464866183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.733174512049405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1408670023575262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9202892960127458, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.12509384314864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.068442179925905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1550218239207535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.672117125718036, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37302098624771185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9084336350375601, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6407103537397312, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.733174512049405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17813965767519147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9442581903483447, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.388612688871095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0381504894271165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9134989571832544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3375947702560784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4937305058353656, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.950449476041544, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8955505191600026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9792068516314048, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9402896421023756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0988893929404, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3277488600059755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15226166487530268, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.590101350612878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8858675980260684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4938917253510435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5878691585805043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.055082733914706805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6807597636056164, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3718802118287907, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7104715059180087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.067496177837984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.769624247079494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.498946640897455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.867685147652523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6823823540812549, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5051005254637243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0791408594536533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08521584292666676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.389848309448426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4993230248088605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.409620664053334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6265727721117568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.458048113682862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4772356855645337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7867958388717757, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5841315976548539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.132237089934478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6693574928612902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8826565281332556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2714092911277386, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6658352372434229, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42622998736506074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1678198265508022, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.626439413870096, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.047601228561149234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2873498458531154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.031702553545286366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5433724551588307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6265727721117568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.838564694213733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3871542220753292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.715441299800073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1141670485803965, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3486878294949616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8826565281332556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.954954199533281, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1398900737180342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7203417654375674, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3497446896097549, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9134989571832544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7036425204359529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5958599270787772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.769624247079494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3220895653964686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.484329039289402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3654112307343106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48639761273077303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7516997622206847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8482258493241313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5880493955656545, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03607843751191514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.223736926620779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27847533490313986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10941818011411164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.438650305467971, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3672909256340783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40629016858770406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.163703779794445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12298671996633215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3533057464866183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2237417709495693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.988489748022684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05715217119193243, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7203417654375674, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2132894145331576, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5051005254637243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7270654551807282, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7398852880705484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33013533033469056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6668346487741152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6265727721117568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.838564694213733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4899309671106082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12989065676532213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1141670485803965, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1862018560908698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8826565281332556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4433991206519516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47779827138577957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6275641213601941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04716780199305809, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6710587152006566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.438650305467971, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22577772299791526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8100655746389249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6833929395258828, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4184271691836243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0514740079922995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5103761423166944, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17813965767519147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898824754194669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6351043024708498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5900623933509989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6519332485183862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1963699415349307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7516997622206847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4910598302967615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1753768261659618, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898824754194669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2875511233099398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8581371640671924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10941818011411164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7415230413107305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5448611786068026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12989065676532213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5841315976548539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.231939494587062, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.733174512049405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723375306530299, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1743288752105905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9402896421023756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7002438504930129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2875511233099398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.520377025479283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.889815236077895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17386717358091486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.256892062726212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9084336350375601, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6962345219969863, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.803926789271532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5113243289483176, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.98980225806454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17813965767519147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.00807173918712, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3826969322252772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.88927810334529, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16327898197942498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7210126853029664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09092725424856662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7007175974982159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20250118775361947, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5841315976548539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0270432733680284, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1743288752105905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0958144240036827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6789931003403575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2224533521230487, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3542298598187119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9939251443789556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.276726292971269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5372254556429352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9439935728948881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.128769169513648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.060024580467827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4335501650670066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5841315976548539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.381783127913941, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8707215909173129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1743288752105905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33386008075744933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3654112307343106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.761897931772057, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.388612688871095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5723374365510403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25545672426708266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3399867257698732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9134989571832544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4898885262499264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7036425204359529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5841315976548539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8886186456599515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2247315476868563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8707215909173129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6357578705954425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41776995887503654, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4330030980218311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5790898100232367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.476750443306731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.415350524779258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.175235636070634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39431994395097414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5930816493572908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20356768490478316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09467484169834817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5691762007370852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8055242289307225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.393890020837597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3760269070894334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8567322228744834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47673983888744975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.801439836423762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.849617727894141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39431994395097414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.72419730807137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20356768490478316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5691762007370852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8055242289307225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8192965309913463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3760269070894334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.30018104605926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.572254297922695, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6103375084764411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.3194720699313915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1519469077293538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7894405304984589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2602665242137914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3389134677281462, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28955397918666553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2224540192853486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.031004507762125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6389725876771966, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7914963307118286, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.830586844779094, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4330030980218311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5224886721206172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.803523634058443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2423710597280984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38981662206153445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9506167448682727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5774652277407935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5011631466773018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33255777350449645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5934897884648952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0933205564229307, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3242246418853179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8824321131057968, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4330030980218311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39036883428900393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6067210156483778, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3460211013212149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.05899081233437517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5934897884648952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8758541291162458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8824321131057968, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0955839140368089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3556266742691965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.3194720699313915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02503478722390272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44993250198888085, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5934897884648952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6402210540196567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9961270504714452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.275456046792318, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4330030980218311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.339346016563271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3325972847550838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3318678461982812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0273461707152425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.051252434375117506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9578426172254253, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14288776242515655, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5934897884648952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3521359051826414, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.784351659287363, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5614816007205558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5224886721206172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.3194720699313915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7894405304984589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7745412980136914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2602665242137914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0154022754395844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4710536061026307, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9245776149401428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5934897884648952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.11423016586201, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8824321131057968, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.275456046792318, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6348674056288117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.211233612614477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.3194720699313915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39431994395097414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1148714955265715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0362933451897416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4107491686596429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35666800750734007, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.316933559095152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44993250198888085, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09675894815458586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6402210540196567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03369059521670717, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.275772341956072, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4602890732323064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.140289748435437, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6274841584858719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39431994395097414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4058795590856974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07415306095958374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24746434781842835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6425234579561523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03369059521670717, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.275772341956072, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7914963307118286, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.476750443306731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.849617727894141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39431994395097414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4207324792777789, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20356768490478316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28056105273901444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.41890497164349466, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8055242289307225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3760269070894334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1203282328476152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7432697598215798, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9551619461916654, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6274841584858719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.211233612614477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39431994395097414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4015061376726531, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0362933451897416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.932046666946993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.051252434375117506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11838920358636129, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7341847461425303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5934897884648952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6402210540196567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.275772341956072, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7914963307118286, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04687601043625589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.339346016563271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6294955395796924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.051252434375117506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5790898100232367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4156181182268052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4330030980218311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9498149112768831, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.932046666946993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.010872299148014797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7341847461425303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7974411579253797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.579367845960008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5539950241440907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9328903519689552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2298693894984987, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.952700194307462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.849617727894141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39431994395097414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5930816493572908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20356768490478316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5691762007370852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8055242289307225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3760269070894334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1203282328476152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0986668829578479, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4330030980218311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5224886721206172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5175888798061503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5875350173824707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2602665242137914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7855464006225585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33255777350449645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.059615017803604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5934897884648952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8905144556139957, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8824321131057968, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4330030980218311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.714541346176842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.373790738718778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34707907929962417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0362933451897416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3007471059035085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.761547711813048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8106655107270448, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5790898100232367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2185975765067587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.275772341956072, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7969415255066659, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6274841584858719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.339346016563271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.159802489954936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.3194720699313915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0791435805243319, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.643181780591533, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6183241170782596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5242672432218002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4954896500152746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.051252434375117506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7341847461425303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.014345225022081798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1683660642077323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6043686719946861, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7914963307118286, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7008646161007477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.992543062604528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.3194720699313915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39431994395097414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27191672264595534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7894405304984589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7670850898861352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0362933451897416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5753541046563178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6562708008984592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44993250198888085, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.004279212120954501, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6402210540196567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03369059521670717, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.275772341956072, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.158316670901447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.275456046792318, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4330030980218311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5224886721206172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6146778098031063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8110019362005647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7758774255428362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9172956081498869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.932046666946993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.051252434375117506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5160791583891237, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5934897884648952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.60658864019902, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8824321131057968, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4330030980218311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4571139869244463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.527708076526674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7481978428719529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.063900423947647, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9694034495010044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8106654791436686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.221137056334106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0363591902960792, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.476750443306731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5224886721206172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.354426847261865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1975834504593923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4575779399078428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20356768490478316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2891258598946562, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8811937720980614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45753197422099556, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29727326042290225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7740310761008302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3760269070894334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1203282328476152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1849337025649336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.60267499756634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8790531099786123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5930816493572908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5691762007370852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5840680373510745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3760269070894334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7914963307118286, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2232967542836, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.409380523080499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5930816493572908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.203890574147846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7805145481519519, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5368038892425613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6477664373743106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8055242289307225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1533520729884692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7914963307118286, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4422400434627819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.507256637283234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24559364945367745, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6178218701839122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4422400434627819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8155797730219314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.697660436370816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.033817838868087646, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24559364945367745, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2710991655068393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6178218701839122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.10380309314437, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4422400434627819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1340804878887651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.507256637283234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24559364945367745, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7147326213924331, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5576471294761325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6178218701839122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2772753542973145, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4422400434627819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05844092556556024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4963481566223296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.055825108320990136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6934496936901208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24559364945367745, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6178218701839122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4422400434627819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4131376476504958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.507256637283234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33850302076156247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5541184195255648, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4341214317964611, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14723690419599522, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6178218701839122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10289740439624961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7097588136687454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.946626344042944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6816324743136795, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0001746619327325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11558356473971498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9189393442900748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12106404668109538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2388766334263761, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9526260911444013, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8658260851640309, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.152700944806485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7484547705511744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4887519861577424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1197887317527515, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6556791207001633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3326731097227732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2205290012756347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.382754721727011, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1465754359502386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4961444198638534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11558356473971498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9189393442900748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12106404668109538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8073500793100206, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6704882422508072, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1960621412218897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0080778580987235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.015233113697203371, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1663662547765205, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3591106427316175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1197887317527515, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4129777997373885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4422400434627819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7097588136687454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7322392661031198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6987925794520324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07151461726085223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0080778580987235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7231223444538397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.040536517613279366, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6178218701839122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1197887317527515, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9785140101984178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3326731097227732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7097588136687454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.382754721727011, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.364297089463257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0001746619327325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6815778007931538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9189393442900748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12106404668109538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24559364945367745, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1960621412218897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44210854308596337, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7231223444538397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38158301359199825, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6445725838943888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.185991821930095, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4422400434627819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08368962053427653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9736945666488862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4293160998446357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17565227566632696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7833633764244767, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6178218701839122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.017624810301167027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03641696568963598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7097588136687454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.382754721727011, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5146534321132307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8566735048733007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9855382458352087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6853508193663987, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1960621412218897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0080778580987235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7231223444538397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4138436960347549, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9687311483530119, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1197887317527515, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.014382062983383737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7097588136687454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.460928839249708, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.507256637283234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7043730319561144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18535855355699418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24559364945367745, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2676082790313121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1429664457185764, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1663662547765205, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3866649714749825, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3311141134071693, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3326731097227732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7097588136687454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.382754721727011, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.969182923277321, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9287450661404465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3370590152150243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9189393442900748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4099320287912681, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8098205137973304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2388766334263761, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1960621412218897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.11844111559884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7231223444538397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21520056206499055, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4887519861577424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.8095338384244783, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8035297846308405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3326731097227732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.382754721727011, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.507256637283234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.096282798032004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2388766334263761, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9823732169261493, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.704908022195203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7231223444538397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5123317136899146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5326616652399855, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4887519861577424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0912255902589747, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4624475730066173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4993152388612025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.382754721727011, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6744967711017127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.015839533240735393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9189393442900748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24559364945367745, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4999489005662365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0080778580987235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7231223444538397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4887519861577424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3326731097227732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7097588136687454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1740526531796434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0890039626085368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6816324743136795, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0001746619327325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11558356473971498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1099921029621551, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12106404668109538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2388766334263761, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.965139554992725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0080778580987235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7231223444538397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1663662547765205, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9976822063199063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2119555720645385, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4422400434627819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.507256637283234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9986609810309948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302670853624518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8758903751667243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24559364945367745, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2917200276318261, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35491980924303657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4350822169565801, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.674219643939443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7668535784964328, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.798668177711047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.056766468856546404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04127263124915803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.507256637283234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11558356473971498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08367387636094503, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12106404668109538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24559364945367745, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1960621412218897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0080778580987235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7231223444538397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4705231046224072, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.090680883712959, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6178218701839122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1197887317527515, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3107432666958063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0579553149412764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8727483391697821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2178168478299956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5704942935161395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.446529837210998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.045864610389127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6195057956299332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7866543689173982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8910863584455737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.016396085835490293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.178596648156692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5613473508275909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9402896421023756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5168321085818157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.505782219255245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0579553149412764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42318332140689985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2178168478299956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5704942935161395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.096425320336407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5328724146205424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6195057956299332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7866543689173982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6161782480265314, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.016396085835490293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24095475077002315, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9175475147410004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5613473508275909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9402896421023756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5168321085818157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9812583833881523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0619748362439836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.027641434541907817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7097588136687454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9364103410738793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.151692144911469, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3219011308336666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0001746619327325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5699814562726011, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18156410756482416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.683216542103179, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2388766334263761, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1960621412218897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0080778580987235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7231223444538397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5747138210554568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6539052919136941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8993215262953727, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8788656490481084, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0579553149412764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3326731097227732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4831242817774926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5043684178127918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3219011308336666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0001746619327325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8910863584455737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24593753126472606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1960621412218897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0080778580987235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6795270349767715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3160152308545494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44792733924853834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5168321085818157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3107432666958063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0579553149412764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8522382191593787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2178168478299956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5704942935161395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.446529837210998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.045864610389127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6195057956299332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7866543689173982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8910863584455737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10224507368831894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9633847752051197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5613473508275909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5675441429310004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6361095444106419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 9991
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
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3107432666958063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.336573286225859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8727483391697821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1325636900036442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3807600563715512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6579347765080144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3219011308336666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41459155164507666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8910863584455737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24593753126472606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8324906888688176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1960621412218897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0080778580987235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2506748926045899, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6781453051402191, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8539949101486761, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6539052919136941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4928450164499667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5660958103054479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7097588136687454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.273041622850668, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3219011308336666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0001746619327325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9189393442900748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3117205026405483, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.741814834111179, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1960621412218897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0080778580987235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3802332532226216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14805248743742527, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6539052919136941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.334558226508422, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3326731097227732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7097588136687454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.273041622850668, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3219011308336666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0001746619327325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33409365757224785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1013148861823985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24593753126472606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6890088418660558, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2388766334263761, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1960621412218897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0080778580987235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2667457941852075, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5340203837583156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44792733924853834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6539052919136941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1197887317527515, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3326731097227732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6992013037741056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.273041622850668, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3219011308336666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0089181116106913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8605672756131315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9199834053772394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24593753126472606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2388766334263761, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3879978537352555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0080778580987235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7231223444538397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9672177342191073, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5040883066713087, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6539052919136941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1197887317527515, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3326731097227732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.75513566171987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.273041622850668, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3219011308336666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0492762120408723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9189393442900748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.35221732780728054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0360720852070438, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4863088912715074, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0080778580987235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7231223444538397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5947893318943597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0119800531721157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1197887317527515, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3107432666958063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5378625142725975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8727483391697821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2178168478299956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24237383293878728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.446529837210998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22535321294338884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6195057956299332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7866543689173982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6842022295627717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.016396085835490293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.178596648156692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5613473508275909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9402896421023756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5168321085818157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8979379989333085, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3326731097227732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7097588136687454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0120001709742632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5120812619782276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3219011308336666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0001746619327325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3868243840921612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24593753126472606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2388766334263761, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8687628073482825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0080778580987235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7231223444538397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44792733924853834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6539052919136941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1197887317527515, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3107432666958063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3563878126967126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9426507656912106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2178168478299956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5704942935161395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9845826070674955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.045864610389127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6195057956299332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7866543689173982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8910863584455737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.007792140549366236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.009112028641065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5613473508275909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6292964176793314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5168321085818157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3326731097227732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7097588136687454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.961260038193266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3219011308336666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0627329748669918, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9189393442900748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24593753126472606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.744829144338129, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03548740871862016, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1960621412218897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.111808929750052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7231223444538397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1813169950547031, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.386210499681857, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6539052919136941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1197887317527515, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 5
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9988, 9989, 9990, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9847
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.10941818011411164, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.061243968760414, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5679361536201265, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.9703640038214008, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.6425656313942378, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.10274279142832105, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.0465685849762116, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5486670848075557, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5121949208124684, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.11164713577653695, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 146
    best_fitness: 9.004188471096057
    last_improved: 97
    created: 84
    members: [9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9966, 9967]
    representative:
      id: 9842
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3736450054906852, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.267102995296302, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 5.408248660869016, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.058393987648585, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.0253323144223687, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.48593854217532606, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0481738110064382, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.987954099176104, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.6716327413710912, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.11711166842156473, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9735623754753504, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.06908668565861237, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6626861661211013, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 157
    best_fitness: 10
    last_improved: 94
    created: 93
    members: [9905, 9991]
    representative:
      id: 9878
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4536823718787817, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.46151291950099405, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.7097588136687454, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8128789725187804, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.21942786243092882, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0454276876795443, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.238775705073635, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.022571366060422204, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9189393442900748, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8418205720511229, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.2388766334263761, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.2756282459890265, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0080778580987235, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7231223444538397, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5531263907253828, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7203417654375674, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.8362611268589095, enabled: true}
  - id: 165
    best_fitness: 10
    last_improved: 97
    created: 97
    members: [9942]
    representative:
      id: 9890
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
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9960165411109938, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3326731097227732, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.7097588136687454, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.988879099662302, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.382754721727011, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5960200984127205, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.05655201682070421, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9189393442900748, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.24593753126472606, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.016094601934024122, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3546767692851063, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0399901207671394, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7991050558315371, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4934610273660702, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4887519861577424, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.606391028531341, enabled: true}
  - id: 166
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9929]
    representative:
      id: 9929
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.3277488600059755, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.15226166487530268, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.590101350612878, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8858675980260684, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.4938917253510435, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5878691585805043, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.055082733914706805, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6807597636056164, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3718802118287907, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7104715059180087, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.067496177837984, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.769624247079494, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.498946640897455, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.867685147652523, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6823823540812549, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 167
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9951, 9965]
    representative:
      id: 9951
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5614816007205558, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5224886721206172, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.3194720699313915, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7894405304984589, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7745412980136914, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2602665242137914, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0154022754395844, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.4710536061026307, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9245776149401428, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5934897884648952, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.11423016586201, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8824321131057968, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.275456046792318, enabled: true}
  - id: 168
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9964]
    representative:
      id: 9964
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4330030980218311, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.4571139869244463, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.527708076526674, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7481978428719529, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -4.063900423947647, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9694034495010044, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8106654791436686, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.221137056334106, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 169
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9987]
    representative:
      id: 9987
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.505782219255245, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.0579553149412764, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.42318332140689985, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.2178168478299956, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5704942935161395, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.096425320336407, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5328724146205424, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6195057956299332, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7866543689173982, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.6161782480265314, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.016396085835490293, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.24095475077002315, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9175475147410004, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5613473508275909, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9402896421023756, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5168321085818157, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 458
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5932731543439327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28655507525372803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6990806858415197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44740583433920317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8418545659053607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5920284260532701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7018868561449665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
history:
  - [0, 0.755371037383564, 0.007598998639916452, 0.0751546427074745, 0, 67, 5, 6, 20, 0]
  - [1, 0.8202174319568203, 0.016912241444670205, 0.1107857510568161, 0, 103, 5, 6, 20, 0]
  - [2, 3.7933975913601827, 0.054244710201046216, 0.39166249155061683, 0, 258, 4, 6, 20, 0]
  - [3, 9.999937510772849, 0.16129312990291278, 1.0662539091035919, 0, 362, 4, 6, 20, 0]
  - [4, 10, 0.21634342975586957, 1.399500479423599, 0, 458, 3, 6, 20, 0]
  - [5, 10, 0.38018443902283944, 1.7420754163225771, 0, 532, 4, 6, 20, 0]
  - [6, 10, 0.4083885826809936, 1.6106626601249994, 0, 600, 5, 6, 20, 0]
  - [7, 10, 0.22154364977114505, 1.1532920525149526, 0, 700, 4, 6, 20, 0]
  - [8, 10, 0.4153998021323405, 1.6138041106418377, 0, 800, 6, 6, 20, 0]
  - [9, 10, 0.8382931309757343, 2.3336554619101135, 0, 900, 4, 6, 20, 0]
  - [10, 10, 0.524332204158713, 1.4429081564989612, 0, 1000, 3, 6, 20, 0]
  - [11, 10, 0.4166411860293785, 1.5163038107774969, 0, 1177, 2, 6, 20, 0]
  - [12, 10, 0.3517157167389676, 1.3441643522388749, 0, 1200, 2, 6, 20, 0]
  - [13, 10, 0.41263856563812723, 1.5389021766498097, 0, 1300, 2, 6, 20, 0]
  - [14, 10, 0.3609015791502298, 1.5996998183197217, 0, 1400, 2, 6, 20, 0]
  - [15, 10, 0.3363181769798139, 1.458713330623147, 0, 1500, 4, 6, 20.01, 0.01]
  - [16, 10, 0.455250900164726, 1.706975135919448, 0, 1600, 5, 6, 20, 0]
  - [17, 10, 0.3614124184564401, 1.5906382457607688, 0, 1700, 8, 6, 20, 0]
  - [18, 10, 0.3690835142979143, 1.4635967545530517, 0, 1800, 8, 6, 20.01, 0.01]
  - [19, 10, 0.5971386710606261, 1.8437750998651852, 0, 1900, 4, 6, 20, 0]
  - [20, 10, 0.5704186554902146, 1.7729340589905183, 0, 2000, 4, 6, 20, 0]
  - [21, 10, 0.6113058942218434, 1.9483509976483615, 0, 2100, 4, 6, 20, 0]
  - [22, 10, 0.6491518868562552, 1.9953133765558524, 0, 2200, 6, 6, 20, 0]
  - [23, 10, 0.6480886015180732, 1.9744463543321606, 0, 2300, 5, 6, 20, 0]
  - [24, 10, 0.48595604496476297, 1.5555044412611305, 0, 2400, 3, 6, 20, 0]
  - [25, 10, 0.5469710015277625, 1.60422765707953, 0, 2500, 5, 6, 20.01, 0.01]
  - [26, 10, 0.8060465691438055, 2.1055770249355548, 0, 2600, 3, 6, 19.98, 0]
  - [27, 10, 0.6294947797627585, 2.14142133337376, 0, 2700, 6, 6, 20, 0]
  - [28, 10, 0.5788024011471852, 1.8066211291106389, 0, 2800, 7, 6, 20, 0]
  - [29, 10, 0.5312970897711378, 1.8712593241798632, 0, 2900, 5, 6, 20, 0]
  - [30, 10, 0.652538574785207, 1.8796873740418378, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 0.5517692018143229, 1.5991100987297306, 0, 3100, 7, 6, 20, 0]
  - [32, 10, 0.44870800923206283, 1.7622293930244608, 0, 3200, 6, 6, 20.01, 0.01]
  - [33, 10, 0.5490974703108045, 2.0023809004207087, 0, 3300, 8, 6, 20, 0]
  - [34, 10, 0.7774458321675988, 2.49712470513567, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 1.3818542860202365, 2.907894914129736, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 0.9708348583024582, 2.520092386693064, 0, 3600, 5, 6, 20, 0]
  - [37, 10, 1.1593791765983963, 2.72044873642288, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 1.6271685246086582, 3.2992682392140367, 0, 3800, 6, 6, 20, 0]
  - [39, 10, 1.0684973404316898, 2.700854763606087, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 1.2878517867744095, 2.96857653745454, 0, 4000, 9, 6, 20, 0]
  - [41, 10, 1.0011497428136535, 2.6772239776032265, 0, 4100, 5, 6, 20, 0]
  - [42, 10, 1.4790640788447262, 2.93206480500047, 0, 4200, 7, 6, 20, 0]
  - [43, 10, 1.2398376267770594, 2.6672031558359124, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 1.4499575149624528, 2.8737717174148516, 0, 4400, 6, 6, 20, 0]
  - [45, 10, 1.2682494388796244, 2.8120604541595156, 0, 4500, 11, 6, 20, 0]
  - [46, 10, 1.204579395489503, 2.8797980376804535, 0, 4600, 11, 6, 20, 0]
  - [47, 10, 2.2852216123560507, 3.751704569911119, 0, 4700, 9, 6, 20, 0]
  - [48, 10, 1.1141434987982068, 2.530324120996399, 0, 4800, 6, 6, 20, 0]
  - [49, 10, 1.4299237950080104, 2.975290620625253, 0, 4900, 6, 6, 20, 0]
  - [50, 10, 1.4203588676420242, 3.1955801550171494, 0, 5000, 4, 6, 20, 0]
  - [51, 10, 1.2111079680218684, 2.947399151754662, 0, 5100, 4, 6, 20, 0]
  - [52, 10, 1.5869211986140506, 3.3787249459478788, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 1.2184425988472452, 2.8427855517145053, 0, 5300, 5, 6, 20, 0]
  - [54, 10, 1.0681691841010124, 2.617586922860062, 0, 5400, 7, 6, 20, 0]
  - [55, 10, 1.5000354163033143, 2.958347912647962, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 2.3066926384836055, 3.7946594414337036, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 1.7558728008380373, 3.459662143829348, 0, 5700, 7, 6, 20, 0]
  - [58, 10, 2.151517783185399, 3.658174946996335, 0, 5800, 8, 6, 20.01, 0.01]
  - [59, 10, 1.5780638937434452, 3.026892933965234, 0, 5900, 10, 6, 20, 0]
  - [60, 10, 2.0101754935600358, 3.422634687100113, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 1.669892237257231, 3.344439382497538, 0, 6100, 10, 6, 20, 0]
  - [62, 10, 2.0519478156024253, 3.6062170793157944, 0, 6200, 11, 6, 20, 0]
  - [63, 10, 2.6171653319084047, 3.962674085000999, 0, 6300, 6, 6, 20, 0]
  - [64, 10, 1.7288740588787734, 3.1808220423360996, 0, 6400, 6, 6, 20, 0]
  - [65, 10, 1.8054877839529864, 3.398221381881125, 0, 6500, 8, 6, 20, 0]
  - [66, 10, 1.8907651009065316, 3.4549890221968624, 0, 6600, 10, 6, 20, 0]
  - [67, 10, 1.2735358594878592, 2.869418492410888, 0, 6700, 3, 6, 20, 0]
  - [68, 10, 1.259253361208876, 2.7617026238993203, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 1.7546216811197064, 3.4113644026785974, 0, 6900, 4, 6, 20, 0]
  - [70, 10, 1.7515977296963539, 3.365190550276682, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 2.0864405083335535, 3.2750895648358114, 0, 7100, 9, 6, 20, 0]
  - [72, 10, 1.8955880012568826, 3.4423476171130165, 0, 7210, 7, 6, 20, 0]
  - [73, 10, 1.2740279687947178, 2.889170317020769, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 1.53388364798619, 2.984403642127494, 0, 7400, 7, 6, 20, 0]
  - [75, 10, 1.6418767318958445, 3.090405252262044, 0, 7500, 7, 6, 20, 0]
  - [76, 10, 1.4851169126757506, 3.1094404073400446, 0, 7600, 6, 6, 20, 0]
  - [77, 10, 1.5029686623400424, 2.7769344989966136, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 1.2887960924068491, 2.899793256387653, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 1.1270833531705073, 2.597587622992121, 0, 7900, 6, 6, 20, 0]
  - [80, 10, 2.485474830594069, 3.8364340126996734, 0, 8000, 4, 6, 20, 0]
  - [81, 10, 1.1704154282238513, 2.7603753740804176, 0, 8100, 4, 6, 20, 0]
  - [82, 10, 1.5426243336329777, 2.9563498308263347, 0, 8200, 3, 6, 20, 0]
  - [83, 10, 1.7492156460685515, 3.271218816369235, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 2.41421223398048, 3.6093866095235994, 0, 8400, 6, 6, 20, 0]
  - [85, 10, 1.7116870254418501, 3.3061566933210016, 0, 8500, 7, 6, 20, 0]
  - [86, 10, 1.7109979013789423, 3.240614482847177, 0, 8600, 3, 6, 20, 0]
  - [87, 10, 1.2382172038020782, 2.8381553505679737, 0, 8700, 3, 6, 20, 0]
  - [88, 10, 1.6991498798703644, 3.321891913265341, 0, 8800, 5, 6, 20, 0]
  - [89, 10, 1.6324979266639814, 3.2300944040949853, 0, 8900, 5, 6, 20, 0]
  - [90, 10, 1.4592966586697502, 3.186516843261333, 0, 9000, 3, 6, 20, 0]
  - [91, 10, 1.066333500426864, 2.614138863302208, 0, 9100, 5, 6, 20, 0]
  - [92, 10, 1.0322263507072098, 2.1810879679251496, 0, 9200, 6, 6, 20, 0]
  - [93, 10, 0.7059196039911414, 1.7734354388757214, 0, 9300, 6, 6, 20, 0]
  - [94, 10, 1.1681096898104775, 2.318601263939979, 0, 9400, 5, 6, 20, 0]
  - [95, 10, 1.8662904778494593, 3.2791669710015876, 0, 9500, 6, 6, 20, 0]
  - [96, 10, 1.952371987618007, 3.558015392594694, 0, 9600, 6, 6, 20, 0]
  - [97, 10, 1.5870560520615768, 3.1175345488714057, 0, 9700, 4, 6, 20, 0]
  - [98, 10, 1.259418558461622, 2.7290554983600126, 0, 9800, 4, 6, 20, 0]
# checksum fnv1a64 5a26082c4f2530f4
