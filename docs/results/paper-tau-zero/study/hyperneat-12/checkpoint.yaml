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

rng: 17288989847260712434 15143436197254577790 15846694330533504738 449505658363018529 17161707604466355014 15013827468124486145 17231130083076412740 12081740900093244913 2097490032375823538 1788499727213507508 218217738339798427 10889872744863076740 13542149432591765940 10420599176656962488 16925565290230878268 13108016415727321519 8334381901299771100 6132978774853254021 10303807319938098793 9317753988951947417 13798608417054027945 538683482785218398 13256976512546020819 11518867547885982325 14549786374733561127 11032656300388376172 8205023938413074494 9811119041153002489 3598323995881135450 14884197039372981432 17917446449789211644 11401896349679815062 17951130841048927284 8285163960920994976 16717204471080170128 5945188701450304879 2380122824837689953 12679675970821152604 461915248444970345 604992216377667037 6761100040635996321 15763969882576054435 16378906001225869086 3987055430544535761 17535529794312583936 13744721325414635498 6868432519791466673 8251352692237224423 4591400039535551134 8670384593643292521 4232654668976819527 9401046286020494134 18137390487644641861 11886272589922729470 7360152522409161649 1958983065788503893 13749644901996219206 11765172626839899662 8346222850910781763 166173029201842877 14326057095784929444 16099233069026950386 6369741540031242118 8264113832092814227 8673444521036345414 7135263880653704158 18436474099725614534 6735651162727874700 15576286244342126581 1354502447938762529 17631581427283051111 16363475136153831205 18332735784682266172 1759684951074318365 101295600479570986 12872387104923344843 6447750876613037668 16931202691538487586 234038991216675426 7607333954067604069 5511424660985055616 17666349134608366960 7772533338575591215 14951756501790722596 6621947598727104518 8014650748849056364 5581419832221086600 3031371551990458257 2200231271670463155 15032789593491301296 8346384218363373367 16763816752040841861 16686273223914918286 5235158380092384652 9136159049115382028 16543768377731254298 4966580827250654425 14811096082176992039 9682286171325362363 2456628499304706845 18080325628907186896 5681127911995206739 7173348127012180488 15160495361124404431 17137955434559072857 4839641761872348216 14097617385252850741 4813915979427607896 14199027992508241739 10750741854696964049 18003696799422447337 17842480144501082196 10302940520492605418 1620862787492874547 15617286407941770248 12087067421282905228 5023797842728891289 17075621966515119915 2183906841406385490 7739922270848587270 13050271983886367512 10890139204272026088 4207561048220189180 11863791252911306905 15441480896028608672 7982050463777065433 13755124897785314169 13502686865517385942 15378021569468634764 5373725541239296576 13738094379201108343 11790430968231452756 12636310497758289717 3114273000176040443 6533408569697380837 1902272897693208397 14993435036858948811 9815201608156142405 3296696985829257432 8819701026009722064 9629163244848569061 10232199790002988767 6089352174345958784 5151910773433640836 1910690952318372371 14567215959294731431 6812502507718572255 14217479206660440561 1143272056640411127 5895654475795367595 7205095654972334431 12052322950773006036 5581618548227174221 8903350702811755930 6921316609558397267 12436163572111792000 8414196966479078870 11996557658988801327 18016770612860895769 331553751500711473 9302139563578898928 7288437956135194367 16443235270768055982 17242074922313854083 3585378314732283545 6402623611989847202 2983244988185750424 344493673817093796 16736612771709799397 5550241736914606170 5247799462977789009 16013841064811352255 4152131906024669139 4632434930779601171 17786564715104652596 1399956111677739577 7721304743776726691 11473571900360808722 4661314645970731125 7120122067806410925 9041490146928243702 10553650810074533951 2115074769890256660 10629789384762071069 9926412842912389910 3902252210440209653 10731172274604047027 1708509915462395640 8924748238150004088 7135838968307014413 4345876394099741705 15365590848997659913 11864792001513945738 17212959769623808214 6885230859070877489 162297589894210327 9576773019373038503 6084500412459794052 9462310450325731425 18353915513502111605 14567812861484079412 17390279877168809820 8457866108415078167 8208580056028485356 18394043133249780815 8092768987897779621 17190227714110642970 6150119846989010748 8104097976080782280 91798767947356197 8620550844064195937 12493064203007222752 16069213410369695508 4489730478563792943 17787206163224176769 5759694388899127162 11528062911498127116 9981094710707620129 16586165695427968111 115889611964151592 10903515086042275584 6608243542228367593 12482173428030879671 10958842292960812928 5273391743487997595 12289267353792049210 13471237644873059054 810357491421070409 108734145867773019 18050923112306655330 16492043668862934958 2464582752073385086 8323196807901772880 16450554405241669344 6013345176805889324 3720212259966656758 15262764883145612609 4650998989602777200 13194259171647841739 13414578147333887172 1018546001123548905 808952263614947046 10478289365723461556 10609270347767824407 4752542990042649810 15659328002026938930 14143671152734759385 9158961982164139071 5538272040802423270 10764532358566391089 9943282722561456382 10118798214419025912 8099752817715862534 9966415538756758671 2545061597243997775 213098229971914649 16909115899810262503 6759481912275937606 12639464879873787598 16254489582076092090 12177282283294511748 12920602841057770755 14646461191499218417 5049923284789786520 1842213371747028401 11228967071726366644 8504736572573846267 16829761883591462628 8823329837188701246 9816195601780285343 13171340574955380151 8522620051209957181 421956786184034058 14647839647152247601 11831283478007948118 17342263253787622431 14420507103409362151 1113949519733321004 14821743538627910847 5994551106681618778 17164024772932726626 12512935351569880146 1339499534064928554 14813483466153399492 5215721623632137963 441956893630568288 294099249331622691 4653847546832776560 8911489251649270438 14645704668663057671 16852060801626999999 17821458261656927384 8455519504227021811 4524630519657640562 14727043412154432962 4957184990681597834 16371274337092284143 16982965520802076175 1936388772723060516 12839260446822269952 13882407967481767770 1617926465313421404 18425100731033624375 1786973555003846041 7413036256115953424 13917745055775239124 17772848739773982787 17157641003833769530 14445782837983101882 6452471033860598614 1104792648254222008 12303021293745729913 210
next_genome_id: 10100
next_species_id: 17
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [1, 5, 1], [1, 6, 6], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 10, 16], [4, 11, 18], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 5, 17], [11, 6, 19], [12, 5, 21]]
  splits: [[0, 5, 7], [1, 5, 8], [2, 6, 9], [3, 5, 12], [4, 5, 10], [4, 6, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1704576779469438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5460357832006545, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2823160270175342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8085354549850612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065240623166867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9454898268361908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4109648266468587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41676769678103226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8868585095523975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9887354953146446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5300355562441618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8085354549850612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2199934809572563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9454898268361908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4300114488923388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3826749338605291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7032021374187194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.50821616156733, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5332691798750444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100500174714322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3412470481154917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49493568931602827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8550442341513207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0536297059243847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3013629553664132, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.734589726432586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7078901486314808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9098845894399006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0824835061426259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7664960773849367, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8183150938195383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9322632291682459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9992735983761997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46340787037081765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3741907230666594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1886293021603205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5460357832006545, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4019287392923957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8183150938195383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8778373862844259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065240623166867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3529388315448148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3741907230666594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.058598149620828655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3805368953545036, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.224690872944141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2801861682615736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1880576291462737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2199934809572563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8846662373518496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1872454756483997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3826749338605291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9259632667085561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6813218958794778, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2670895480813904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2801861682615736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.671836526816328, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9537986641009533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1872454756483997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24017619504534105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6765893076195162, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7523963878817834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.558620249104163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.562284228158388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4624870709019604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.541948188555605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11141000031460527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6041635677254047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1704576779469438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.503839130639598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7043054274442024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7987361995550406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47886637146454464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7664960773849367, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.735337004456736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0380119451661933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5300355562441618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9773448646400215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2199934809572563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0724549618929735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4300114488923388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25596422973612887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10654305288595967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08557315487794809, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2033803166764705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5332691798750444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239538270946104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.046775346332095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09342162854118163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0771140577617664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0536297059243847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1982005398238822, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.734589726432586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9098845894399006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07907201505673964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9454898268361908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31850748482202607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3905965976016376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7182656323727532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8698445132279662, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7195007814768644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8183150938195383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9322632291682459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0824835061426259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.058598149620828655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9658175918851837, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8183150938195383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9788916686464333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8320310627522445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.013666904086389708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9621318959283363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3741907230666594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3205012937880249, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6920950324734869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9746862089754222, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3412470481154917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1416078080934313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763995975440745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9104098204597346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7639295572481353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7925531517402074, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9590122562775384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1791897546137369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3761612536806382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29653826160969726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.785767948684648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6079732885128055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6305422431915142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7034879327406891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47072180139200587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9537986641009533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1129690669232941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3826749338605291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3191145038692724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.558620249104163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2774108790001764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7064572853769748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9537986641009533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.02826466730855204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5823877106088091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9958363695644414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.633091568332997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8320310627522445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9332755837607037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9045993804131471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29653826160969726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2740450184554408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9098845894399006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6634613555634734, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7485775802470026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.031903970275328694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2542635908272755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05596931975714903, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2033803166764705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3182667344602885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13404942490102875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9773448646400215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25667249206559606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455034464978453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6573112982324189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6519567751606132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7497294309701585, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19048727981386387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08539093363590466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8476999346060804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4791545852059498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14340746497490886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02479485693254703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7805551494952557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3727702312218464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8720999475104565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8620947826756271, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8366121617451818, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.233305525094412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9773448646400215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0724549618929735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5977688108145722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14051982115281778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100500174714322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0012921161739508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0824835061426259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7961300525753445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2708519791647646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7639295572481353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2964061921556467, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5503110918217442, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9587917726103155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.620514202588545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0724549618929735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5977688108145722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5406174205548995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8415894466823683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1564696516687427, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.224690872944141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8183150938195383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0633805019968334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1880576291462737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2199934809572563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9419007990139814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10296592773368929, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3741907230666594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.006737687909245338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9658175918851837, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.626898005455038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2656942695767035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3216029572678076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.234348760172712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6573112982324189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1982005398238822, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.490056178763008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1859482207988974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1872454756483997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24017619504534105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7777013828485377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6300476456004926, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3116494105868707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8588300090104022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.575475069694239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25766194687700916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31850748482202607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.00606789161522614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6368346068798565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0824835061426259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43432359614319027, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8183150938195383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9322632291682459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3741907230666594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07714951716874228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9658175918851837, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.480974436437096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.562284228158388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2922750811169377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0942999269922018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7805551494952557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3727702312218464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7212520665403973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.94702290292562, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.734589726432586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3846679943362923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3412470481154917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1416078080934313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5484347286239457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7805551494952557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5866229555976572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4165278946829595, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9587917726103155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9537986641009533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.02826466730855204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24017619504534105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6300476456004926, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9360052480640915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9322632291682459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3245189899405053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1153511106801002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4709413489516514, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3741907230666594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.058598149620828655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9658175918851837, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4336408449746638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.562284228158388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8126623308228134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9430950128153122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2446866466860753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8720999475104565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.94702290292562, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.552337938264582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2070770382424811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9718738535433857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7002250941014397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11141000031460527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3951066308211086, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7651133745215146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5916520886475911, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5679323845353068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9098845894399006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6129554632796868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11141000031460527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7343904387661928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7664960773849367, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5332691798750444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239538270946104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3412470481154917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7485775802470026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04473194065511696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7805551494952557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2714734949855526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27745253440097095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.410942928211166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2801861682615736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5004767600056476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4573511770605908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9537986641009533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1872454756483997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8158896585432072, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3191145038692724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5658540564773953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9356442246094026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7057324106372524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1920123478870848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3823938403685303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9816536869747265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6853500351297801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23212060666626846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3116494105868707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8085354549850612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8023934720207231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31850748482202607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3264866642621791, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8620947826756271, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31165353854075806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9773448646400215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8691083746468371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455034464978453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05758446453112559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2033803166764705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3075055345584403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9322632291682459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6983370901632107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.296472846884923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9228257814144714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0507889973186124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.058598149620828655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0341061342179043, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9903937458882544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9322632291682459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065240623166867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3209042790096046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9262554147055266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3741907230666594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.058598149620828655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.680416041097243, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7304596466274806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.368954841438005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.562284228158388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.75233448017429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08437914095376414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4474036040157172, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6041635677254047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25831019379267295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3191145038692724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1799770070396107, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8620947826756271, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4558871793801962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8126623308228134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.325475173242654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.401656752781391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4104225782964424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2446866466860753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8720999475104565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5482998751650545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9098845894399006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7797363989614507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8320310627522445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.013666904086389708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2967853903159985, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.496244523897319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.562284228158388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7064572853769748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25500986277901755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6041635677254047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6140510725335977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.944553732681428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6653190971087137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9969919291209841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8320310627522445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.053248154718500494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7777013828485377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1790663027453716, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5149587774606793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.558620249104163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.562284228158388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7064572853769748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39857862400900845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1174360771949825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1471201824107271, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32963117638567446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33706803379941025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5086441694723856, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.724383374511426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.417087437962387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5692586276040423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5193786148275925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9009677043767004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6041635677254047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12057545392360355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7639295572481353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2740450184554408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8114127273736216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239538270946104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7485775802470026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1791897546137369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3761612536806382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29653826160969726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.019140175913645252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.368954841438005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47673965762056214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1387234230850343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25831019379267295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14267430510804346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.305847507296365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8536246969524584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4815025428240056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25500986277901755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.369856888893031, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25831019379267295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1233653524342486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8047579728334648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1264109216571696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.422172024211132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6853500351297801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24017619504534105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.296775507950664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6300476456004926, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1623746056308106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2662503364222567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.214418109206953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5460357832006545, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6920950324734869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8853333264776914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1416078080934313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16746500774497605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5481179056104746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.329460405452407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0380119451661933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5300355562441618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40952155263207735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0824835061426259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03514004911091728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35035011587549214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.50821616156733, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1980835128918454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8041571303665362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1791897546137369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3761612536806382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29653826160969726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2670895480813904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8042438246704797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07502492030915076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4293591247719237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31850748482202607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5963221159781721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1852561250651406, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9097617494971952, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09924784286131194, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7605962014671321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8126623308228134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1387234230850343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4104225782964424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9629689950339049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29653826160969726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4674399533687257, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2033803166764705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3182667344602885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.046775346332095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4836086009140914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455034464978453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6573112982324189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1982005398238822, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7139782845544149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.562284228158388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43739422904110437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9537986641009533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0137159444572277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32409306966573237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8720999475104565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6300476456004926, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9485404460813711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7064572853769748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39857862400900845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5224579677603396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5164602900470218, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3191145038692724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1223667795947807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4558871793801962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1920123478870848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6867223631557793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.327550385866676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5307041040676025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.734589726432586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7064289239850892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.562284228158388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0824835061426259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09241395204617886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16056468296648974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7664960773849367, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13829817685938217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5656038847768516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.636492343155419, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1704576779469438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4963761817967733, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6508027345795778, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3619310047876076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7805771827934445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1827847937161371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8091267409837166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7664960773849367, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8041154586662741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0066498523031132545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7404932136630031, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1834348893193976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19764931923010165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5460357832006545, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.543558964931504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.412657560445446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.554029620594297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.494012078415661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.02826466730855204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2446866466860753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.94702290292562, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.734589726432586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4243449849247352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4096529399606594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3970423547108954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7664960773849367, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7171437148140132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7064289239850892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9862152289984882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8085354549850612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065240623166867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9454898268361908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31850748482202607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2446866466860753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5821633709070129, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.89088071643629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.550947220724814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8320310627522445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.013666904086389708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3727702312218464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41003228667669583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.945911599536619, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9098845894399006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.660113332581371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5499334825460713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5332691798750444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.056742998387953714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0354835300213123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7485775802470026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0536297059243847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24631964670192746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7664960773849367, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3766397282088478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8320310627522445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.013666904086389708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8094022268764465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04008072129357587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5236764208564524, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2475457755250492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.833909906225101, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5004767600056476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1416078080934313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7805551494952557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7639295572481353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2033803166764705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0221138785016897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239538270946104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.046775346332095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.225291225282034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455034464978453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9509613553124117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7664960773849367, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6615185658746092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9893107044833238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.545060749565708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3412470481154917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1416078080934313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5839076342072236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3237519923949763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7777013828485377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2740450184554408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5332691798750444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239538270946104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5014964877194301, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7485775802470026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3058367190471376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4543493696571922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4650759799860986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8085354549850612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065240623166867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9454898268361908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31850748482202607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4247009459895444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.531113032926888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9440556399378681, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3080854371255621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9587917726103155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3412470481154917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1416078080934313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.02826466730855204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8397552623234372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6300476456004926, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1791897546137369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09480065407218058, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3761612536806382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29653826160969726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2801861682615736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5696152485911825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0594298683720762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5892506884496489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3588587760372721, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8816764544334479, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3085420777413619, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.562284228158388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.90600619550891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065240623166867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.40811328046066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3727702312218464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.058598149620828655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9658175918851837, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0901993349206158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1387234230850343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3761612536806382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36174369019135455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8119285534440934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4558871793801962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9773448646400215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8320310627522445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1727837772838763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8842227429224543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7777013828485377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.483637386583629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2563684963877246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7404932136630031, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33920624998275606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8591859304330436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5916520886475911, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8913984992893489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5332691798750444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239538270946104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7485775802470026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4822820670453543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5719666761791689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7664960773849367, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.224690872944141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0380119451661933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5300355562441618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1880576291462737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2199934809572563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8846662373518496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5133516734268526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3826749338605291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7032021374187194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.50821616156733, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.265237374118834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8130108314237161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7404932136630031, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11141000031460527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1144532079956293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5916520886475911, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1780716741784472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.483637386583629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5815134804512951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25500986277901755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17442796693925994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07965934688524423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8500507052140682, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2033803166764705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.953202712608694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9587917726103155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07581449117031341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455034464978453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1698962636693366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9990728012749013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013110313668590168, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5149587774606793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0380119451661933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.562284228158388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2286663958516628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9417297170640535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8846662373518496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6041635677254047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3826749338605291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0702002433022673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.50821616156733, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8183150938195383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5534574294051833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065240623166867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1483148565288372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16774285291561306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3741907230666594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.058598149620828655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4297146104688836, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07901995625171016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8183150938195383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9322632291682459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6992816792518666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4557688027391642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3741907230666594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7777013828485377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9658175918851837, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2740450184554408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6585376865602663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239538270946104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6326540831143941, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2446866466860753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.94702290292562, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9996
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8084573223912181, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.6872918786366013, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.8351973357943163, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.529221366577772, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6457448878839779, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.100755521335756, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7777013828485377, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.029133316733073608, enabled: true}
  - id: 16
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10074]
    representative:
      id: 9923
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.702396754837121, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5300355562441618, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0843735030639974, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.162666410045291, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7626560204065136, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.1063511955866887, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.29360017672739486, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.8223140454440934, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 451
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1704576779469438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5460357832006545, enabled: true}
history:
  - [0, 0.5492940768071876, 0.005492940768071875, 0.05465407057002305, 0, 95, 1, 6, 10, 0]
  - [1, 9.65848899882067, 0.2368573889977169, 1.0975371142464014, 0, 141, 1, 6, 10, 0]
  - [2, 9.65848899882067, 0.6129641235974778, 1.5258883331868258, 0, 200, 1, 6, 10.01, 0.01]
  - [3, 9.65848899882067, 1.6047903904044198, 2.247289949864355, 0, 300, 1, 6, 10, 0]
  - [4, 10, 2.1275389518373324, 2.6170617758044767, 0, 451, 1, 6, 10.02, 0.02]
  - [5, 10, 1.9081028835016278, 2.8336531690138855, 0, 500, 1, 6, 10, 0]
  - [6, 10, 2.5675169981710826, 2.87871811512842, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.119716015584664, 2.6959881724165284, 0, 700, 1, 6, 10.01, 0.01]
  - [8, 10, 2.4268522172066294, 3.068480147780566, 0, 800, 1, 6, 10, 0]
  - [9, 10, 1.9454008475705964, 2.5861863290784064, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.1919618761002466, 2.86625418832208, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 2.4812712162981576, 3.2524294106299436, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 2.2633544423046823, 2.9820566393520043, 0, 1200, 1, 6, 10.01, 0.01]
  - [13, 10, 2.4750965526663626, 3.0946238050326516, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 2.1970168672515737, 2.722415260829972, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 2.5752206166281013, 3.212297853611765, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 2.7865551281847716, 3.2176506368738846, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 2.385309494153049, 2.8525490586020337, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 3.1026935855950195, 3.2965007178482417, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 2.6076514249589207, 3.027687722563417, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 2.2618391485845675, 2.5632839380017542, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 2.4985068152899244, 2.774958053680733, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 2.0153892971968643, 2.5528616224879563, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 2.474720562419093, 3.2232773492184372, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 2.280613306591616, 3.0051719813185733, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 1.8422329387919887, 2.512199224011475, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 2.24333576671513, 2.8854338316977097, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 2.6540472950109795, 2.776765017491025, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 2.473468383805515, 2.913640089560498, 0, 2800, 2, 6, 10, 0]
  - [29, 10, 2.937081129333227, 3.2179137929676824, 0, 2900, 2, 6, 10, 0]
  - [30, 10, 2.8275886751058437, 3.412992162492107, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 2.6557782509301835, 3.024209883766447, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 2.533729133455926, 3.169403914145017, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 1.8118885548311967, 2.6080503041311216, 0, 3300, 1, 6, 10.01, 0.01]
  - [34, 10, 2.0398278012425775, 2.8554268569818317, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 2.0186079566689146, 2.623972985600377, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 2.2605962117120955, 2.5315418124899676, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 2.0554437032170054, 2.3374335328159113, 0, 3700, 2, 6, 10.01, 0.01]
  - [38, 10, 2.286997227314172, 2.656328373694151, 0, 3800, 2, 6, 10.01, 0.01]
  - [39, 10, 2.4387233071622862, 2.603443500586874, 0, 3900, 2, 6, 10, 0]
  - [40, 10, 2.554544033156706, 2.8692977543536884, 0, 4000, 3, 6, 10, 0]
  - [41, 10, 2.196737905119721, 2.140210773996445, 0, 4100, 2, 6, 10, 0]
  - [42, 10, 2.585111738729304, 2.8461699255927906, 0, 4200, 4, 6, 10, 0]
  - [43, 10, 2.5210630094606667, 2.8722203819320846, 0, 4300, 2, 6, 10, 0]
  - [44, 10, 2.3135478220225982, 2.8480958872097304, 0, 4400, 2, 6, 10, 0]
  - [45, 10, 2.2537388770202247, 2.576164129846046, 0, 4500, 2, 6, 10, 0]
  - [46, 10, 2.4319221328043996, 2.876285935029195, 0, 4600, 2, 6, 10, 0]
  - [47, 10, 2.1885453486888604, 2.555135802773835, 0, 4700, 2, 6, 10, 0]
  - [48, 10, 2.0858008198542346, 2.6784618192414222, 0, 4800, 2, 6, 10, 0]
  - [49, 10, 3.0172163050545078, 3.2900838968749366, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 1.98403453202717, 2.7247449797502936, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 2.2947149394567843, 2.610510168032126, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 2.0054994807400157, 2.614020416262389, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 1.780300600550723, 2.1693303533331063, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 2.053703946116566, 2.4926286256737846, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 2.4985530565504295, 3.1035629000054823, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 1.906088518768052, 2.538496853144579, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 2.046008178142243, 2.589725017809352, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 1.7406888146740969, 2.46073872425867, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 1.6084049681982597, 2.417333508157539, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 2.1473498185106346, 2.948514805842628, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 2.330371858977147, 3.031475917669096, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 2.4699429959645944, 3.069287161221003, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 2.1763929016164356, 2.8197550635857134, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 2.135001745526339, 2.7211292294903475, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 2.0930406936775494, 2.712948725496969, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 2.187001583787211, 2.749034798651478, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 1.7892819408187117, 2.528349173055136, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 2.043291785888903, 2.5979324552078418, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 2.2149448739357513, 2.404442595357606, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 2.105399034805608, 2.329237428034533, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 2.1652217553031075, 2.673176163965153, 0, 7100, 2, 6, 10, 0]
  - [72, 10, 2.097135769531538, 2.7746130447554114, 0, 7200, 3, 6, 10, 0]
  - [73, 10, 2.244080632505854, 2.361278115529485, 0, 7300, 2, 6, 10, 0]
  - [74, 10, 2.6210135085695994, 2.5813965954696343, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 2.760485805850781, 2.5334446888000675, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 2.654733109678601, 2.561165018980828, 0, 7600, 1, 6, 10.01, 0.01]
  - [77, 10, 2.757058074514266, 2.814673578303593, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 2.3929922414985096, 2.709499539724095, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 2.806493208253112, 3.093859454595904, 0, 7900, 2, 6, 10, 0]
  - [80, 10, 2.222498747442003, 2.9916572967026154, 0, 8000, 2, 6, 10, 0]
  - [81, 10, 2.350122478810286, 2.8255564688610315, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 2.0515289215852626, 2.649417889908118, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 2.2690683922682964, 2.5423363067697986, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 2.1643037041845874, 2.6685746933084786, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 1.8817487085830535, 2.6166724791848694, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 1.9845517501252479, 2.496219824930107, 0, 8600, 2, 6, 10, 0]
  - [87, 10, 2.2882457005052537, 2.6967355745915946, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 2.382777994771874, 2.477872680629223, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 2.4270969442998616, 2.566029329279208, 0, 8900, 2, 6, 10, 0]
  - [90, 10, 2.0186526042325967, 2.110892450863585, 0, 9000, 2, 6, 10, 0]
  - [91, 10, 2.1954309044347404, 2.5497940722626176, 0, 9100, 3, 6, 10, 0]
  - [92, 10, 2.0831519806569423, 2.444956674696721, 0, 9200, 1, 6, 10.01, 0.01]
  - [93, 10, 2.0335333107925386, 2.8709245930509697, 0, 9300, 1, 6, 10.04, 0.05]
  - [94, 10, 1.8436156931362426, 2.659554700920604, 0, 9400, 1, 6, 10, 0.07]
  - [95, 10, 1.8358495468670737, 2.4100959535019593, 0, 9500, 1, 6, 10.08, 0.09]
  - [96, 10, 2.464000104150728, 2.906822861309976, 0, 9600, 1, 6, 9.93, 0.06]
  - [97, 10, 2.213770047576904, 2.8870905749410216, 0, 9700, 1, 6, 9.87, 0.03]
  - [98, 10, 1.962183125499821, 2.6115095395384125, 0, 9800, 1, 6, 10.24, 0.12]
  - [99, 10, 2.9563772332208043, 3.190072014391037, 0, 9900, 2, 6, 10.14, 0.07]
# checksum fnv1a64 c76c4890fb860955
