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

rng: 17936882843916448972 7590847407827238639 9566279587683192124 17545400487971241503 413714647225213043 11986191990394612783 636942378591342011 8677347654929524166 16955906612291553797 8771973665639154263 4251734657183923577 16346084315854900746 11170365512172191522 17387963430359720314 1601821744449666378 14368012393812163269 17452643321147735978 17191787492533431390 13448294859502957628 9906510841974857202 5314998020638386581 10844231814642117998 12448530969516580349 4387619688410556832 2837080892627942773 772672873875450430 12627941264298781201 529061225527425911 7248988414443019711 4359311347681053306 3559151589960299716 11302089697441918794 14910743700140666926 5409971694073538209 13088499914982292526 6854445790916490909 3365548950050311251 12653675144192672067 16201935355980429327 14362363766107683089 10629147486740410953 210134226265043985 8442708549079712395 8604942210555330490 10110064535352247028 16220302409282326927 1993637609656676021 14243718607885366758 12337328796795863995 17134200825221039163 11354869499186448461 11572815122064297247 11688763166515630816 15907488206749204201 13853080978426408671 11842917845285381553 6694520018726633553 7338698360801140256 12190376521594074883 9120545240800502746 7603952485306820022 16871823342671631305 1757008889955863055 8010171889899065124 14819925390011573435 16716335551235768382 12618242135559083555 9183639104113951688 14618451649258093911 16437210604136121561 2429413351128453271 6978847055185284596 15419358638305500435 15295597848346625992 5462848718615541529 5034157373060364340 908500073855962693 4122159244419900857 366323447370623234 7105423728190136389 2356780650153640173 1107705741553470169 322008719584175351 16448935441008188821 16862440432999124198 15225084044222931953 7264094935159034077 6953830736492950834 10121649793265986964 1797539573106774031 17382239450239127346 238362271328432349 14137869716699028456 13653740921061329908 8849589326625951907 16544653765597430408 7713633106525731482 640404512747336544 5397108237961389278 3257917988553434282 14707946524050732996 11262690014923988107 11622734912792348025 17086639936746226812 12008161954275665265 2031031552810277610 1741895301729736940 11837019813419938872 121682194225077019 1073464811655902246 17578259055958214376 3729836183431542823 6802283904375582888 11105668627689632334 5923072867734807692 13310578485529249677 12564839469332071674 7758312762788224470 10381347034953573213 1719848178622631732 12832185063558386106 1229653849700127316 12523239953283274934 14840386244197939228 6090705880460059350 967718028876943003 5809272564045229145 5125303451080633155 10704746831047367239 10231044360981426880 3018859522839368685 13795637616196805977 4669871713973140352 1493396021330469226 17634963013242785791 8899848172418236821 1245055074418853926 15971064004558629082 10851028120759985676 615902597061349145 7510264493102018222 15827965561531662816 5077787623487520651 7719664578326050286 18066933736859004120 10828086267092715712 11112655418288111489 14084842884670086707 6541051845286438265 16509043854587673146 13057158315858503949 12419350938098004726 14646348382565595303 16101437784722932505 18083396903444479612 1377954037171460133 3808065109920424163 11938593232206990811 9796865941791491660 8903032307355420855 18116377142569453939 13320200546097885766 8801672539107997952 3233283511407114116 12317519304182728028 557320833994943060 5572318580820318744 1498385657093191347 18215818554936173911 12224584909301536812 10854991096742521158 2701217424130023480 5237906721736327917 17390986537398823224 16665928487720383945 14837030800306325004 4016412970123800190 9993503818174474207 866794570026015507 3550705808932532030 17755665354421612357 7416104338115069110 13147503152364427871 9490257417437247534 13864942459292826010 5949206567917889824 16101933502815628888 14179015033421680149 15397317766271275689 445557364892605442 9592720923655143112 12705520021628696936 15728264673305948168 9911185616844395790 7934829606263100385 6199940538038748715 11494565612772659394 2812559773232508050 5203617688885577016 6706901128207231650 14630706505772882174 571097618084864536 11326540322924976972 3339506922935861841 15285809266814725575 10069483779207672796 3954201091012374046 11559984702873069450 2394944078310346767 10072257600235038201 2840150277430652291 10573861106813925020 3820416001574530662 8878339576458801519 5800393288758980369 12165814889134852317 13361785645907263256 4340316523099690089 1741346051680065557 1568617536564029392 11079974640024780483 14070600627183163302 17081844643490968606 16692139890342219941 11223067643752945084 4265771284721140130 5407644077359954035 7699366987457478585 16240453506954391422 1536932815082158584 3116434500685659748 17453832385325719532 6220085022074058871 12643914789211927249 12397717308624509202 16832579394215766913 14434595788519699368 10640214926030731997 10156737438007993470 5409039685894600695 11465065616061419741 115108664009580655 11581454675851186636 14247597091222527678 143456775174765428 6951346767597652151 14600142562521207333 5235737774122874707 8937967328198901568 8379122764039421225 8341114870967035551 3222811653303223437 14745092983587834926 6521790086628477741 17993953329676903947 3441937850769040888 439182595319396715 7897131572770916736 4759724404779000322 12740761525479663993 9838635823215252428 10811090381537984959 519137975997132455 16373876500249804027 7935630970444228052 8567367780337573349 14010026657060738616 578680626965559509 18184288490571324010 17796985503147881470 12071598478798465758 17419184792668679436 4715802475662165077 16178050510354382865 3277379146341695657 4152303508093010450 14528962311249680967 4870739241914499440 1169490522924188894 9826233045306988213 1052234817552861332 2097630011430029090 7821747279085500093 13526679851561063140 7293651963392924658 4688678418644040236 16816708937587212959 18314960869319642918 8008889426173674274 13779065473446518871 7951777094338588207 16777332568164051452 15708557911016042362 8534087264853215506 736096421916270652 15022950388027517201 18403788316426457919 3712417075218188473 7449067557312876238 4393978685624979629 5152373686403285915 17500386943082786357 5005546075157242664 1284017798314684932 3123716300397995978 14903821626709115844 2844495929217207484 13608305476080070430 15712651357738933909 2091129379908608863 12440024695901817490 3641678092450366019 224
next_genome_id: 10100
next_species_id: 22
threshold: 6
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 10, 16], [1, 12, 20], [2, 5, 2], [2, 6, 7], [2, 7, 10], [3, 5, 3], [3, 6, 8], [3, 13, 22], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 5, 19], [12, 6, 21], [13, 6, 23]]
  splits: [[0, 5, 9], [0, 6, 8], [1, 5, 10], [1, 6, 12], [2, 6, 7], [3, 6, 13], [4, 5, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5270589701109837, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.034097100238784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7350853459350397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.686988181136928, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3908443564951969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.230708131436408, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.448746807516796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.429163948769989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8403727668548115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3007465321999638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.969623329847477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.552760269085197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8181874089320722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1608404129373304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1532567016720985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9815188815446274, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5998198008769846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2312085146444893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5364435936803593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.518686552157927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025980116505315953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3696199462255392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7272241041015257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03160681069248383, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.429163948769989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3007465321999638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.395048917434453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.261515223507744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9221295167316467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.514062192679285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.429163948769989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1820356723633396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42663836352887563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.969623329847477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.3089018217711965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8181874089320722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1859888449291913, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0594405665745814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.104876229877691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4939256615728174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025980116505315953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8544584963926588, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9386725422018267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2317594206829743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3009248587019173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8577945139664676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.394675575820154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.199247531760282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5779307523155608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6126366668020036, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6833384344619509, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2316675734159557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.885313226388112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4922876304081687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16239861777040154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7360316355594403, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6963717836493384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2472944337652092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.104876229877691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6421719529360796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2375082608742668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9386725422018267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3007465321999638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.588710323840952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.261515223507744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.585321999131453, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9176648153319952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8405915553339594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.814605095621949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6069077723276814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.883617104883115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4958446749105403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3071294885803828, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07923142529738669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.028964719652584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.819084033855598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3794593032817317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29863309993057263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.414477482408187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.592117285330711, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.493522795917665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.033501426385361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15780809660715034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7350853459350397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8837971218688403, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0956581723580274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.883617104883115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1516853930110524, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.476632833774974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.429163948769989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8595001364309025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3007465321999638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.969623329847477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5081954783597207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.218679362375307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5977233641270989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.414477482408187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7350853459350397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.416691012507546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.201185242795982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2629702787835126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07345272701431727, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.028964719652584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2939242929043362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7422648170023742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.798766116775079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2997777035354736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.261515223507744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9221295167316467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29863309993057263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5471499629939587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.969623329847477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36063952798543863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3064708230585613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.429163948769989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8019393002837871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4753811029482495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2887430481892705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.421738871083761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9399851027613713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7585143552592069, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7367790284912028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6470110476857732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.007778745180555768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45873239108248653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6126366668020036, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9176648153319952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5289836505206227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7690012863506619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.625338245805711, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.758766698912897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.883617104883115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7272241041015257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03160681069248383, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0255241928326333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8183051901056655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8157250982087485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.235344187922125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.396451367595935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14818224226956223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3539619603489936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.203616447635148, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0896309856225053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5854222457522953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0899608553679128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777619531399775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.429163948769989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8783359369300925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3007465321999638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.969623329847477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8181874089320722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3492090151523493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4386218405153404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4343792885286058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5141881131722155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4939256615728174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1625353568912173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32761751786703985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3071294885803828, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.437304014528871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5977233641270989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08686453397809435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7350853459350397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3548981172297145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2354096267009207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8577785580066698, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.273644839375215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5863439670481787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2939242929043362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8157250982087485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.235344187922125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.396451367595935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9221295167316467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6470110476857732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6835439680361706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.354747083647619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3677381817378591, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5308699550563286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.230708131436408, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.944815540517273, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3397994118585537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8595001364309025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8828540570851073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.969623329847477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8181874089320722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6372825416758439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9386725422018267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.302050648331544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9176648153319952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5289836505206227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3354193623881634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8268006932516605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.758766698912897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.883617104883115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7272241041015257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03160681069248383, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4411140607878097, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8320846507224018, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8294625650347769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2316675734159557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2887430481892705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1738934501639626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8275937577110581, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.34054266322342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6470110476857732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3009248587019173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09764375390978597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8986188368696759, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.214461986817923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 10033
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
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.028964719652584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10316061879881633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.282918213977045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.54069981897497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32761751786703985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21248194252093344, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9104201158664851, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.308416558627698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.885313226388112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6521019392532903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4478528792008305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16239861777040154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8275937577110581, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2270062749156463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9264831159818551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8157250982087485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.235344187922125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1248399545249494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6069077723276814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.763349436305271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1631043832900003, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.014877781003067414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.235344187922125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.592794617562968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6069077723276814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7185467448918164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4121346581614077, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6470110476857732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6835439680361706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6521019392532903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5308699550563286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.230708131436408, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7681746281162036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.281549320434761, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.4017183954491665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.210739045672689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.421738871083761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9399851027613713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.561449946405266, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2863547640509232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14124792430268918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.394675575820154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.261515223507744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9221295167316467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.914025684019476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.30810719432609, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1047764350346061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2612798489986132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.272310418107514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.030348001983579814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3585456384433285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9399851027613713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4854189797098671, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3751779772118957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.020201816142039197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.539405266871478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4649578840196948, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.816872037720276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6521019392532903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9221295167316467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4837796222729784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.585321999131453, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6470110476857732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6835439680361706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9458785521028186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5308699550563286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.230708131436408, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6137410826834906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.235344187922125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3381976566711287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1927859299737964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29711063641029867, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.774985120993863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6470110476857732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3265129329376337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4171060739517802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2755280097477493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4759865776582803, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.429163948769989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.816872037720276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.556855131676694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.261515223507744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.218679362375307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42184590527818827, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6470110476857732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1927687903106294, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4648694574286751, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.814605095621949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45873239108248653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1164954883132652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3651590991858285, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15483829771869662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.798766116775079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.044297976131904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9221295167316467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9399851027613713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7580323104600133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4316548489030479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5783135862485387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2833924924625086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0245746816069783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.326756558322146, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.080267438484298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2266582812931499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15780809660715034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7350853459350397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.157507408706205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3548981172297145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.192219811225445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5467822454946264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1516853930110524, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.028248811258476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8215105748210632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7350853459350397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.30719086046206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9492853396894938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2783373023216642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.24081929180176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6284182885186755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1460495552408427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.321541887467681, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4302973123339042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7486074470236508, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.448746807516796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.429163948769989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5289836505206227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0537921760052984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3731370988820215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.148383818531004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.883617104883115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3555531689637121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7468299199498498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.808119672142646, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2612798489986132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.044297976131904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5073719893367219, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9399851027613713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4814693011891436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9176648153319952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.806015627440587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.104876229877691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.814605095621949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025980116505315953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3696199462255392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9386725422018267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03160681069248383, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15096292522489296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8183051901056655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8157250982087485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.600032258922795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.396451367595935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3539619603489936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2783373023216642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.448746807516796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38241839705152003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.278968415163591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3007465321999638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3268247880783464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.262968679029643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.218679362375307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3064708230585613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2176728033378628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4939256615728174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.918134674153041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.421738871083761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4126414290019872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3071294885803828, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.448746807516796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8183051901056655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8157250982087485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.235344187922125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.396451367595935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3539619603489936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6660545470490726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9861709808529255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5712196512775649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8183051901056655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9019562523298319, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3268247880783464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.396451367595935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1581831249454304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.429163948769989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.806015627440587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3007465321999638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.814605095621949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9084095376576222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0462030876884425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6470110476857732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3009248587019173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.339913598682049, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.044297976131904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07351277909858692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1503362674419018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6126366668020036, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3651590991858285, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6900788805271638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2612798489986132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.044297976131904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.261515223507744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3585456384433285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9399851027613713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20629913406694445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2671018573391413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.816872037720276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.627238716909254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3585456384433285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.414477482408187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3007465321999638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9121931014392346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025980116505315953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9838580891098048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9386725422018267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.965909717987616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2939242929043362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3331101988266247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.7741093068127674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.261515223507744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9221295167316467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313296101323418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2476558924202865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6470110476857732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15780809660715034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7350853459350397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2606091770848729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7580323104600133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2316675734159557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.885313226388112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21495438657254445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8275937577110581, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6963717836493384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.157669048722977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07844009486804127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2887146498133832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.282918213977045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.54069981897497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29863309993057263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.448746807516796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8595001364309025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8157250982087485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.235344187922125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.99567001119233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8808040634301442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.218679362375307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0231187800758914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.414477482408187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2640668058832167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2612798489986132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6126427826086458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514919148826718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.548841091647461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294579604485433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8183051901056655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8157250982087485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.814605095621949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.189830089426086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8335196081422014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6020279888475126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19386968226418044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9252332084762601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.743037701163981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.252022712197945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3548981172297145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4276646188128197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1516853930110524, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5418903938247954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.414477482408187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.083477942241551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.235344187922125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8581326091501049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5088390792213326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1491145582012119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7174027997753194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.557288949907168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.585321999131453, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4731432331220273, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.049780545415795796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.806015627440587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.814605095621949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.261515223507744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2711949776309375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6258552205270163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.585321999131453, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6470110476857732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2671018573391413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.010324811001114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9399851027613713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16970827083717743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.752345691266979, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.235344187922125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6521019392532903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5308699550563286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7203688425416618, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3007465321999638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.235344187922125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6617222487919232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09080588420809788, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7350853459350397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.992771150037199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.224975329437277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5963389056338297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8436200916889918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7461133950972698, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6963717836493384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6854453542169514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.104876229877691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2709821353160127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4820842082376977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3696199462255392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9386725422018267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4716505192538256, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3064708230585613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5774806820885334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.104876229877691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9215585335928393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.421738871083761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9386725422018267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9348648742729275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1785787500927687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4072200071528698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.024377419217227247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1384570953194424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8157250982087485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.595099443655747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.599146702610468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15948479036115554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4319583296457254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.414477482408187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2316675734159557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.099706287881595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.737436016778885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9797250827972103, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6470110476857732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6835439680361706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6521019392532903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.640031477360778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2632268414559911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.230708131436408, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5987160352072896, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.414477482408187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8157250982087485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.246432035000772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.282918213977045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.54069981897497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2588750409961873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5019964880808585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.816872037720276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8397320248521574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7409492975256222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9221295167316467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1763460661379748, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.585321999131453, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.488295189519483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9176648153319952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44161622235151776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9401796346907205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7510872192948945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.758766698912897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.883617104883115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7272241041015257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03160681069248383, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5977233641270989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15780809660715034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7350853459350397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3968553422350267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.883617104883115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4334723771293765, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.610566145994188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.497488764436446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.885313226388112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9221295167316467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16239861777040154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8275937577110581, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.028964719652584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2052514838088633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.282918213977045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1524813175767326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5062395082407041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6866862438753336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8540426821685887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.252443498189982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.261515223507744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5138406958485182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313296101323418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25084289556222905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2918471064042456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5492618462099397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.534929004804278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6521019392532903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9221295167316467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7396003729271299, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5977233641270989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6651227249496117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4745976958544313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.600032258922795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9547108883868944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9492853396894938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2783373023216642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5977233641270989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6835439680361706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9492853396894938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5308699550563286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6000874417436731, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.014877781003067414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.315168041228002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4939256615728174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6069077723276814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6674692288983894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3071294885803828, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9176648153319952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5289836505206227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7690012863506619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.591047437643159, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.758766698912897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.883617104883115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7272241041015257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.414477482408187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.218889533086909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9569244041345137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.448713004330362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.977695928019851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0283763590570616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7977478961235129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.044297976131904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5308699550563286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25649474640465425, enabled: true}
species:
  - id: 18
    best_fitness: 10
    last_improved: 67
    created: 66
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9948
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6122414877647345, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.1152088859944667, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.9986009951101007, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2606091770848729, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
champion:
  fitness: 10
  generation: 29
  genome:
    id: 2957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9221762924418319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3597636203746208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
history:
  - [0, 1.3598462469663368, 0.024982898226582485, 0.1755706327705922, 0, 85, 1, 6, 10, 0]
  - [1, 2.8468067175749656, 0.04240613044431091, 0.3126410292784676, 0, 145, 1, 6, 10, 0]
  - [2, 2.8468067175749656, 0.03901930158695464, 0.28936645200230504, 0, 200, 1, 6, 10, 0]
  - [3, 2.8468067175749656, 0.04107781588389772, 0.295868127026397, 0, 300, 1, 6, 10, 0]
  - [4, 2.8468067175749656, 0.03933006421731058, 0.2897099088372028, 0, 400, 1, 6, 10, 0]
  - [5, 2.8468067175749656, 0.040987940238242856, 0.2961285582533468, 0, 500, 2, 6, 10, 0]
  - [6, 2.8468067175749656, 0.05134102998004509, 0.3049666674517791, 0, 600, 1, 6, 10, 0]
  - [7, 9.999938964013511, 0.2173143535638753, 1.1746969885647525, 0, 794, 2, 6, 10, 0]
  - [8, 9.999938964013511, 0.1351940029294952, 1.0277702269925781, 0, 800, 1, 6, 10, 0]
  - [9, 9.999938964013511, 0.13739737444828948, 1.0364233016950355, 0, 900, 1, 6, 10, 0]
  - [10, 9.999938964013511, 0.14468061438003715, 1.0526882136860676, 0, 1000, 1, 6, 10, 0]
  - [11, 9.999938964013511, 0.2244139525818159, 1.1437045248611306, 0, 1100, 2, 6, 10, 0]
  - [12, 9.999938964013511, 0.20816386335839915, 1.1768556439172366, 0, 1200, 1, 6, 10, 0]
  - [13, 9.999938964013511, 0.18876416939064244, 1.0922002102515418, 0, 1300, 1, 6, 10, 0]
  - [14, 9.999938964013511, 0.22051932232072843, 1.1724519513944835, 0, 1400, 1, 6, 10, 0]
  - [15, 9.999938964013511, 0.2945881761584521, 1.2827358201428534, 0, 1500, 1, 6, 10, 0]
  - [16, 9.999938964013511, 0.4196765296124753, 1.5842238982489425, 0, 1600, 1, 6, 10.01, 0.01]
  - [17, 9.999938964013511, 0.21057643590356828, 1.1868940687924514, 0, 1700, 1, 6, 10, 0]
  - [18, 9.999938964013511, 0.12740239946791848, 1.003000477388362, 0, 1800, 1, 6, 10, 0]
  - [19, 9.999938964013511, 0.16480748321731184, 1.0584601860218563, 0, 1900, 1, 6, 10, 0]
  - [20, 9.999938964013511, 0.2096725616925569, 1.234866098058693, 0, 2000, 1, 6, 10, 0]
  - [21, 9.999938964013511, 0.18251852264578175, 1.0243896625399194, 0, 2100, 1, 6, 10, 0]
  - [22, 9.999938964013511, 0.2188767721142298, 1.1245774915980222, 0, 2200, 1, 6, 10, 0]
  - [23, 9.999938964013511, 0.3040448546841992, 1.213053505949258, 0, 2300, 1, 6, 10.01, 0.01]
  - [24, 9.999938964013511, 0.2758629564278993, 1.2625460824826726, 0, 2400, 2, 6, 10, 0]
  - [25, 9.999938964013511, 0.35871839976675846, 1.589303989564794, 0, 2500, 1, 6, 10.01, 0.01]
  - [26, 9.999938964013511, 0.33501837238868937, 1.379940045704262, 0, 2600, 1, 6, 10, 0]
  - [27, 9.999938964013511, 0.40973805440523514, 1.5575370908962274, 0, 2700, 1, 6, 10, 0]
  - [28, 9.999938964013511, 0.33963271821661833, 1.2968284137167663, 0, 2800, 2, 6, 10, 0]
  - [29, 10, 0.28117658091923414, 1.422943095154963, 0, 2957, 1, 6, 10, 0]
  - [30, 10, 0.5115817990670876, 1.5691858499515081, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 0.4386364368885504, 1.7241429333500946, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 0.39790322955358776, 1.3183820051349815, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.6920644375747298, 1.7315285548545485, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 0.6111616650653383, 1.8698941477182187, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 0.4999212691187088, 1.4561875913953375, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 0.7775712862071376, 1.8660498995373715, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 0.7644281982055797, 1.9745415823105117, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 0.4209085302664747, 1.3865270137305832, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 0.4205819880382636, 1.3047949636485532, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 0.3872471996741514, 1.2886906262973443, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 0.6439262938803257, 1.5520680311091277, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 0.8412623088151728, 2.16464573052321, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 0.6515215422754312, 1.7847763931045475, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 0.6741015844304736, 1.717113392207628, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 1.1858538937095389, 2.3801000109184622, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 0.6195789151163748, 1.6302824878767053, 0, 4600, 1, 6, 10.02, 0.02]
  - [47, 10, 0.8283070001495031, 2.03819276603855, 0, 4700, 1, 6, 9.96, 0.01]
  - [48, 10, 0.9879994692522106, 2.122701071197295, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 0.7945423042067326, 1.868376586617659, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 0.5646197456798108, 1.553597193683771, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 0.7293892731404619, 1.8331849344157143, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 0.895813766511575, 2.1855315368564714, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 0.7548480604028863, 1.9865488540643534, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 0.8276927583617778, 2.0721855416569976, 0, 5400, 2, 6, 10, 0]
  - [55, 10, 0.6911129471881289, 2.001537317832303, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 0.9159648677922074, 2.0609589291738026, 0, 5600, 3, 6, 10, 0]
  - [57, 10, 0.7161203645285487, 1.8295920827654109, 0, 5700, 2, 6, 10, 0]
  - [58, 10, 0.7082539591264798, 1.9058759453370562, 0, 5800, 2, 6, 10, 0]
  - [59, 10, 0.8872612816863515, 2.162133120301925, 0, 5900, 2, 6, 10, 0]
  - [60, 10, 0.703359687670504, 1.5468144869044533, 0, 6000, 3, 6, 10, 0]
  - [61, 10, 0.553070931714258, 1.525497444005438, 0, 6100, 3, 6, 10, 0]
  - [62, 10, 0.5201823316784565, 1.5101467089167127, 0, 6200, 3, 6, 10, 0]
  - [63, 10, 0.6370109574271742, 1.6175922533465819, 0, 6300, 3, 6, 10, 0]
  - [64, 10, 0.8742256355299506, 1.9369242595312404, 0, 6400, 4, 6, 10, 0]
  - [65, 10, 0.8849363787945986, 1.79228204488746, 0, 6500, 2, 6, 10, 0]
  - [66, 10, 1.0560102943374545, 1.9356700574215868, 0, 6600, 2, 6, 10, 0]
  - [67, 10, 0.9029091144956815, 1.9005334529256306, 0, 6700, 3, 6, 10, 0]
  - [68, 10, 1.5141767137727271, 2.878468737345661, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 1.3405010432707218, 2.784247407399142, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 1.2221724415833628, 2.476898586357797, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 1.8926395397712157, 2.9162657397354943, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 1.3537175295503445, 2.458063519312521, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 0.8461930705026159, 1.92724710199615, 0, 7300, 1, 6, 10, 0]
  - [74, 10, 1.4687766706800767, 2.7011071157379467, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 1.5161835448687828, 2.80452514069683, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 0.9944168757996675, 2.374524769732448, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 1.0629371445162554, 2.275579673188291, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 1.4230894192109504, 2.763690357495699, 0, 7800, 1, 6, 10, 0]
  - [79, 10, 0.9982512397429147, 2.2261153638095923, 0, 7900, 2, 6, 10, 0]
  - [80, 10, 1.1404793622990579, 2.273832680189632, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 1.1591637428466868, 2.153803737273206, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 0.9115479468900355, 2.245554501381592, 0, 8200, 1, 6, 10.01, 0.01]
  - [83, 10, 0.8157068971779401, 1.7653261849203803, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 1.2604969266931922, 2.374029926266994, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 1.3970321486198174, 2.569717940070755, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 1.3715286106146605, 2.746990748782484, 0, 8600, 1, 6, 10.02, 0.02]
  - [87, 10, 1.0116560788667959, 2.03395729755959, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 1.036295525579587, 2.260310536612638, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 1.4893743404387054, 2.537548745030778, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 1.471905758012018, 2.5180284073931074, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 1.2229631325734898, 2.495899119016886, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 1.3838619162024526, 2.388933252554216, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 1.29258452680054, 2.5776646412239135, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 1.2456489832698008, 2.4677484417708686, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 0.8292731260781714, 1.836684991552276, 0, 9500, 1, 6, 10, 0]
  - [96, 10, 1.4622283367521454, 2.7557012890126322, 0, 9600, 1, 6, 10, 0]
  - [97, 10, 1.3947672783032738, 2.8040565943790416, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 1.372800763705644, 2.6303334098051847, 0, 9800, 2, 6, 10, 0]
  - [99, 10, 1.0993869809411205, 2.5010757734062805, 0, 9900, 1, 6, 10, 0]
# checksum fnv1a64 037c352fbc70a940
