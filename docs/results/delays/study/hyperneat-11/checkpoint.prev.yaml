taugait_checkpoint: 1
generation: 99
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

rng: 15165786255041051005 15446158970024501916 13414740035255161072 16136008849228544670 4593262730522494939 5096593386845202597 5246579629303438368 6508372064276366011 11069633616700747288 8491318516891727211 2448558441912267143 6038992169643752049 8494334340008528925 6690378671267528671 12433244716932960875 10878581038659466136 4776662673421098060 17876291084775584995 183246379808244458 16041759516341586858 13298331943182501979 1541558649777324166 1915091663747075292 2245441715865921055 9669306302835830983 8966553336356856754 16005334028251434816 13194529769160740231 8418375789498099603 10119445973063365867 13416107096654688494 16638552507671845027 3516494021034522728 14463292132283937507 11556732010625949723 8905656744644817496 9465404521701775508 12507220969338634453 5052285132154154353 18303175814394397885 14002984235205585904 8832778688854077368 9843471485038685165 11310196225329374332 1393747498231022733 12948480991792763327 4755246377402633145 14987005984560958682 9022632059517180293 7393088488052873795 10660258581503222842 6514878529056729673 7870318771844068041 3004791803117618272 15860639160113842455 13193813725319087573 15786412515084013209 6830728125242302256 5180208020035403886 779639828064521713 11276300555972015858 7169858498279819503 5267858182529721875 13066913185223301979 14678559795028546752 12016229941357197632 15500556364145761305 12456063606165084440 10760467606667281721 6643320589281272699 15211055719244790168 3837122329688595756 17315534753764128570 2589358610534383656 5109262260624367694 14242492998758526005 11374637316577870491 15600677096143449856 17707323738500419925 15175865908029488622 4877466930869233277 3535282816491919017 8969728131229066117 2592310536599531391 14854197648200405954 18055630432685016922 10274899352866173417 2764479958734616717 11776508286114880399 1685928482773501729 14646831165267654736 17852685049835170966 3050394148544053552 9016841071348173560 9530913441768879852 6291999914969207611 6702755506544076470 6126815583886106942 334500330419995153 2753750566074908255 18036262468922225529 4560365224677216571 5867234325910703981 6949976259675306309 4237242401074376762 7478704817267897839 2197876698512595132 9062566149757652676 15100227244455156171 17363690311428945318 662200742773351886 14368871867183181273 9736726777356764668 16404931007288880871 13651564003332321771 4591499568505802090 11399132512719199333 1509758481944559984 11337896586239863002 3940581257239531119 15796752925641307479 1507070521550609451 15116093416937824811 6686818131273017884 15035278292162743788 5723430412547213206 16021317238701566987 14023202940593007752 15386968082804120144 4734796781428820956 5838748359400841193 14623938780968487418 10114968466366720375 17268880182657419420 16821311403994750010 2508382033100411643 11745228863636187966 8277489307109762475 1221831638775005857 2081890631743284659 16237445112839417542 5118981898097155061 8159208215644407539 5597658150592181200 12561664325162277970 1032229964653819535 13158942282187747260 5488728728330398409 1744863095045253175 11670644341435323191 16620598682294521919 3792005196478908863 15679344872291431818 18125023707776262110 11631058296753902007 83417272799812094 8690192070145374403 631492366809014833 16783268976183925787 14249447291809065871 15837887047489568342 8438329561178172992 5762143079185503875 4590247993011433162 398149955693447236 1513091531844783080 5362615849828277549 11586457211688142339 353635279242186596 15319187116292192302 17222845585874280596 4097832174422754840 4024536646004267630 14912026900549624915 18383078307292999103 6394322431526016509 17368688486118130006 9390133742482044488 12359970383093687489 9835861387585511662 8972835843438807229 679386420830011848 2401795514484397971 17107936623476837779 5582509284613214944 8772182303959803681 3245270601635298593 10419217300185800895 13580398336920466170 17827529549190775360 14705869867630182902 16686726994426151613 2481153997876005797 13561071879896133699 11145403894999306071 5790524156206315763 10119009859409312966 16966833428974912623 4358344572097542876 16429696515258123368 5502718719222880452 10020213920826744866 13253457365484696863 3804135394102645187 9939493181067971126 16220551122590955908 10146281467637980424 12237052256615460903 16718478281705755335 5080695255204001374 12136875887117826370 2427148399645989226 6150120814734036015 9418530771999288521 18358847814455478903 8504986239490397661 8461856995251055932 1910258061185615224 8897536617581296265 7663980486142510531 14260698021850094654 7792402160288352615 10794248170829672202 9766111645287397615 1515780715464161676 15114454344521484609 8980065593009661088 9247838458782113117 17283884807624771274 15626738695557573995 6047803823842304686 1655203029804268084 18303427844295000960 10141751054342977506 12201026155163735913 12671639256801129754 86916685297382003 12586673214562565513 492603276423103463 16377659819779764070 14754367085846357733 14166740238282396278 4588794340148957060 18324750025337854413 17801483953572678336 3014118089686348650 15491639427503683484 7435855931109332706 9811994926492294401 4427966684322578023 12508678831809985002 1482711265711150187 4799699268288075977 11369818306247704772 16026423848820212830 7663213799224863268 18311274579214641669 11549023001959905671 11689653779132702970 8455839820666612891 1399392717160727947 15720341524557683988 6427851353807742099 12382859017713908837 17532437756888425729 520364738675047687 4639191979955989752 12743243447847026391 13185936694628590600 8826082579800463507 804358656992728162 17738265862975095047 17248512935522013951 14384538717748725950 16891555439711280283 3150513461470428969 1665666366691851596 15817088080014975875 12853870792668336420 17833049600137988992 7485397973099817434 14829795130520577998 3068286516218110260 15608923531030568529 5063563534084096620 13119356149615379188 3257652877799412344 8086134637563528334 10387166989583164519 10055853207433591915 1341242866390314474 14007666678222328411 17610777876257805513 13150321954439714197 2937477316843813647 1619337023520690587 12929822820526416657 10609658387728546031 13049040446768549193 8460497303764745500 5542767613264111404 6240264176006890998 4248975472239564103 3965323524811516542 3493722853449802964 5489437109126928683 18317714034585508995 13839949966244180490 2015857783641869451 8852588680025620318 16627576979720876549 14754771055673859241 75
next_genome_id: 10000
next_species_id: 38
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 11, 18], [2, 5, 2], [2, 6, 7], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 7, 10], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 10, 16], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 5, 19], [12, 5, 21]]
  splits: [[0, 6, 8], [1, 5, 11], [2, 5, 9], [3, 5, 12], [3, 6, 7], [4, 5, 10]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.692002469738475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8548837543209207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7304045161013992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1636196466810758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4591407995330072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6459725836601335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9011490894348243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2112738332814166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1801629324514007, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.028830639694766402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0870094125484475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23444154580748244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1536213217006739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09963206075006495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6865815086517122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31635586379235386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1671407050777924, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22909287952969737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20471573664867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.575993722740628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.222214696066378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8578562715521585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4862217296511867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8314648199504788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2592092337585532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.561578018061936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9009543456319289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21437793661395893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2678649030964462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.875302778093437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7615470053093183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4179356562912178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0032649206083257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1298295372883613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0295866931218773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3954773636409574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3585910903066451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9726886409873428, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4360281951253634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.578226714714971, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3906198012110993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7261781661598565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5680984900123487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.547483822428973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4780037976290583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.199977818132324, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.031178438216315496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1626854286624124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19534374843503355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2237479500054171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9867664414825128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23672744359057418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1126228935986988, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8568869429661619, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.191062125906348, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.01214159411961735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5921986134690873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6124974671865224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2249751664856425, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.755648527709656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.558934240417639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0071661080617043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.893058018496451, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7649023149256093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0425253630423463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.031178438216315496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8466348723338776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4546368097081839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2237479500054171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4605313554355441, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23672744359057418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4059189518455578, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6886450835725944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5586218155128293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4225937049509856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27220219746859786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5339697209182064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24984420001358904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7482456291178851, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1064607363191326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.692002469738475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3321669720667533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8313911527686684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09276836837805308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.273985184919081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.158508468300688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.214141757808262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042544257403565267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4683732426818603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3769475944547431, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09276836837805308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6102118152875873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2132208237901042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40913509705204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.018775044904250637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.456663678831223, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8245855480620927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04654074486592119, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5235714756261963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3301828784042167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9643793123933506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5343235063700221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6151273992838199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6261805145598526, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1801629324514007, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2622228663492776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.333012120556307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1536213217006739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2088945029187954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31635586379235386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2955283990059936, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2622228663492776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0870094125484475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23444154580748244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6083045977147951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09963206075006495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31635586379235386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7209834480471844, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9737410954523034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8466348723338776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.524567868798117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9867664414825128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1126228935986988, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5121329555977596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9087480187834904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23444154580748244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1536213217006739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14229052325243352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5598404490792139, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4041824414028352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4990493444585914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254284091397281, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04430046808293375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5586218155128293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.802217712935853, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4225937049509856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.404829170589307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.617122559530491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.65873558683781, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08867809793472992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6347607542730846, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1038602828529762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5010639532069807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9314250894688942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8578562715521585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2263459944595571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8379710198945385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2112738332814166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2891313581705055, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4179356562912178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.637316544266713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6852507229459368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22101254076262727, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15828331955026884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6686255917175548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3585910903066451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9726886409873428, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23347468734826665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6419662860717708, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3145483333081172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9087480187834904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8660549426946407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5719491886817923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3112753041828396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8132546924136178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4041824414028352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8049018722111003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23347468734826665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6419662860717708, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9543356551568348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14605116896557946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5250119305467114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17471097532866636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7649023149256093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.678699053317422, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6886450835725944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09891735445467265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7526743885174696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.686578269586147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26061324723669466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4108690996048836, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8245855480620927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04654074486592119, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3672083016476777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8361785216851115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3301828784042167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8757199234287107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19267850013184856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9011490894348243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3265100652751087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7488900345077574, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45261148569239407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23444154580748244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1536213217006739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2132208237901042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.524567868798117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.637939918388539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15480399953758472, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7209834480471844, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4062367666475226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.861048352990304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5719491886817923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4546368097081839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2444185311297949, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8271259488109325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30356930991255965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5339063573800846, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8548837543209207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7304045161013992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.747253153204836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1438060229751157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4591407995330072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34645431978043895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7649023149256093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9011490894348243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2891313581705055, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.996364460552716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3874958396493513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.984905611107535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.66752947991621, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2132208237901042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7861421634456066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26061324723669466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0791560403193022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3769475944547431, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9600737110800517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3672083016476777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1438060229751157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4591407995330072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9279453005090466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8990533146693112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17282902552216434, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42096319061853604, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8548837543209207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3313338125117513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.333012120556307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2275247418163766, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5733366583033885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2202671047495566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.617122559530491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08867809793472992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3095447932578486, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29201942449451157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1915553457244377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8466348723338776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8578562715521585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4517396117500638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7809589816304412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17978313949657987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23672744359057418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3349623270936442, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5029194257799805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3959691069729163, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8578562715521585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7158221859819391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9598911047166099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08280190581421139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5029194257799805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46859782679768885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4824788813471592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.61774083276442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9009543456319289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31992974923948836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026880098578506123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5245853811052368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.239775993910505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7526743885174696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.028956047540000446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26061324723669466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3769475944547431, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4687674734924208, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.692002469738475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1355514258743055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10112276907075823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7045986075470902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42096319061853604, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0878824512279401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05301119654873965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.333012120556307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5816399427016838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.343976113545204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7378084430420285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8046326240385785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1671407050777924, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2622228663492776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0870094125484475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23444154580748244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7910517636461709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7129384831934981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2733139309696155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09963206075006495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7813734658871292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3920377740469354, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09276836837805308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9737410954523034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2824842955711831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0722021115662379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.427736984613063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09948645381257654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3769475944547431, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2622228663492776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5586218155128293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.003139816177341437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6441411598090774, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4393260626527165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5807556650203483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5339697209182064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08867809793472992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7482456291178851, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6886450835725944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5609152975112699, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7759455070866323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5191139062127992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06220203730219209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4793737446141515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019499850977628963, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0564199635191054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1421208019723235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.661781058114774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14229052325243352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4041824414028352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8379710198945385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.00243395530677476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8660492331343694, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.031178438216315496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7977536948040371, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8466348723338776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09623852291666135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2237479500054171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9867664414825128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23672744359057418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1126228935986988, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2622228663492776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09276836837805308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18950745719864392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1536213217006739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0810842196210084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.148987323437296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3769475944547431, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36229205875042864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669559897302655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09276836837805308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9737410954523034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5649915286510709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5250119305467114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7649023149256093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1553356743509126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.692002469738475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31083570561059115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.621660497466795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6856631486713226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5191382182203164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8245855480620927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17873967009817152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.571058085952406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.127751529593568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0126871617678534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4010370142659585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6642724984474118, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7593239687216946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1801629324514007, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9600737110800517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04654074486592119, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.841845381113688, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5235714756261963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.969501383386387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8373747265041225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9011490894348243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.190578930670746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42096319061853604, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.031178438216315496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9597636040965822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8466348723338776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4546368097081839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2237479500054171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.811919223227862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23672744359057418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1126228935986988, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2622228663492776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3607475383903558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9834721238795514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9480687063413205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09963206075006495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7935648612055763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4360281951253634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3134491189173003, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8245855480620927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04654074486592119, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5637839395532044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3301828784042167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7713498536167047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9011490894348243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7247807391564476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.337660863344139, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04857451884625885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8379710198945385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7091676747577926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35873880769820987, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9643295240655345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9263251674880202, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7365013550100408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17877314113052234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3769475944547431, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.949279277051791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14605116896557946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12655464307187336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9279684738178633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6609563646055167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042544257403565267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22810016574573191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24384705506683313, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5279676121130525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8578562715521585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6217139157986289, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8379710198945385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.814110512943423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14605116896557946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.273985184919081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.526667755224425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45687084659571053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3305243313088675, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07183640875958108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4329654107235768, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.814110512943423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5616749370252977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.561578018061936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7707127177121699, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31992974923948836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07183640875958108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.32989229626283, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9600737110800517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.534785281411507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3974729838971287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.176504349695188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1355514258743055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38202808994111603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8990533146693112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5605538445332412, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6878572321734717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5001509406184876, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6957462093601088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1355514258743055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7649023149256093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8040474019788484, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4436761653580077, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14605116896557946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.273985184919081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9279684738178633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042544257403565267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07183640875958108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019499850977628963, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7280571049734754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6970900177037325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2572705168985407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9761040078797756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16825316056619707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6686255917175548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6298351932046761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9726886409873428, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23347468734826665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6419662860717708, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8548837543209207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.637316544266713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.8540370249726585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1438060229751157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4591407995330072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7443584428510417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47902536071685087, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28898867746842577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2891313581705055, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9600737110800517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0870094125484475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1536213217006739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1355514258743055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48776298425825315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42096319061853604, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.031178438216315496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8466348723338776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3772764383426757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5126123773371574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.269538540988167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23672744359057418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1126228935986988, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.447908237667229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7961086293535128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.131013517777997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1355514258743055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8990533146693112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07472493850629283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42096319061853604, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5029194257799805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09276836837805308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1302013389858705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2132208237901042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.524567868798117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2008036925851786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3769475944547431, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4935372618652143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.639512947147869, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9077366220894962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2315458870043257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3391236109171423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2722803077209751, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.031178438216315496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14605116896557946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.621137415035699, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3078573560544529, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03819185536139785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.30630353568978586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5123539315479162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23672744359057418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8790413531208452, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7741097097410217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.637316544266713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44459756853271715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5680984900123487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9277930413940921, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2598940933361081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23347468734826665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1114116130223533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3874958396493513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.061048391660891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5719491886817923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16825316056619707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6686255917175548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6018932289540202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26061324723669466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23347468734826665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019499850977628963, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6915132423085569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6697626430103274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4225937049509856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3301828784042167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34219459941157737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9011490894348243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08867809793472992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0652981391226484, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9320066191809455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3053532441518056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9737410954523034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5129483190373568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2132208237901042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.524567868798117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20536855113255353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7840712619218526, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6886450835725944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3874958396493513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0146159861502222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1242445347903518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26061324723669466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39973403884859315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019499850977628963, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9643295240655345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.692002469738475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5250119305467114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07880510623547454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4504309874012451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.435134414372629, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1553356743509126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5384523705384094, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.609003520480712, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3874958396493513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9737410954523034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7526743885174696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7401024681589728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019499850977628963, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5595517437770545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9834721238795514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0295866931218773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29351140583833474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09963206075006495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8990533146693112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4360281951253634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.420771187317425, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.742475396727891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.954606355052309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19801712809614136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4225937049509856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08800398679493521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.617122559530491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5339697209182064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03078292974347826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7482456291178851, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6886450835725944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3874958396493513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8671427667543279, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13655471753651005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7649023149256093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13342066376961936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2622228663492776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1322423650439728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5680984900123487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6450619472123085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1408511988146595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08867809793472992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7482456291178851, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9600737110800517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.692002469738475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3208576833886404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8902710160223757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8360872540499499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17877314113052234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8548837543209207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1502375919087868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3672083016476777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9009543456319289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29973239133016083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3549690360315703, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2112738332814166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013324723224534984, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0301335006530783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.637316544266713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2572705168985407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1536213217006739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6686255917175548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05336665146523062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31635586379235386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7209834480471844, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8245855480620927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09276836837805308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9737410954523034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5235714756261963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2132208237901042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15174881922680983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.002459558387235, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2622228663492776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0870094125484475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23444154580748244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1536213217006739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10112276907075823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31635586379235386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7675616576218394, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.031178438216315496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9643295240655345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.692002469738475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3739492369428363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.38519872716084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23672744359057418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5029194257799805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8009794544260758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0428167687035583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3301828784042167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0640651171073568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9011490894348243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.00243395530677476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1801629324514007, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8072710743872973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.333012120556307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.131013517777997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2344727930286202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1671407050777924, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2592092337585532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5073894815756776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.561578018061936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.81141269264296, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9009543456319289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.070619042783356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8046326240385785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2643015384363485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.573267477433673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1553973153522374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4591407995330072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2794390961637228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7649023149256093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2112738332814166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8665677609960367, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8502799369672034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9643295240655345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6889026095065551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.131013517777997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6223548820324043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25859420988409954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.882459961985685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.058919209780785846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7930283326086166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.324874855864429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8781659630615986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9999901866629788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.724149499168806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8923413038281027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6001841353144441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1671407050777924, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.94662635507515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09276836837805308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9737410954523034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23773531414010074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7649023149256093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2687019933086736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5316941058241673, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5029194257799805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6889026095065551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.131013517777997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8578562715521585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8431106107921336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026880098578506123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8566219028794386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9087480187834904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8660549426946407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.3341428840860665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.025512610028711302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0783124828038297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1368560464805326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8923413038281027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6582429413699271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.656349366073385, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6886450835725944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4236978206858908, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.686484471935071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9976251088629848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5837472839719485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.664346220847225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3076339685985164, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3895394379024528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6889026095065551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.131013517777997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8578562715521585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4145108295592297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
species:
  - id: 0
    best_fitness: 0.27145863207889986
    last_improved: 70
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9958, 9959, 9960, 9961, 9962, 9963, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9838
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8548837543209207, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7304045161013992, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.5284697000073435, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1438060229751157, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4591407995330072, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8529158949890207, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7637973882823849, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.283024461021873, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4295312665005476, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.525915946778204, enabled: true}
  - id: 36
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9923, 9957, 9964]
    representative:
      id: 9888
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6411765398450078, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.6839797269104513, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2572705168985407, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.36350664348818224, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5485807427459026, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2733184981180255, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.125310736040446, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9726886409873428, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.1529167663428932, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.7045478715780904, enabled: true}
  - id: 37
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9914]
    representative:
      id: 9914
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.09276836837805308, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.273985184919081, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.158508468300688, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.214141757808262, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.042544257403565267, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4683732426818603, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3769475944547431, enabled: true}
champion:
  fitness: 0.27145863207889986
  generation: 70
  genome:
    id: 7029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.692002469738475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
history:
  - [0, 1.6907363492156052e-141, 1.6907363492156052e-143, 1.6822614269290393e-142, 0, 64, 1, 6, 10, 0]
  - [1, 8.59612906057841e-12, 8.596129060579087e-14, 8.553040423022649e-13, 0, 128, 1, 6, 10, 0]
  - [2, 8.59612906057841e-12, 8.59612906057841e-14, 8.553040423022666e-13, 0, 200, 1, 6, 10, 0]
  - [3, 1.4719909955123973e-07, 1.4720769568030032e-09, 1.4646116866225762e-08, 0, 340, 1, 6, 10, 0]
  - [4, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 400, 1, 6, 10, 0]
  - [5, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 500, 1, 6, 10, 0]
  - [6, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 600, 1, 6, 10, 0]
  - [7, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 700, 1, 6, 10, 0]
  - [8, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 800, 1, 6, 10, 0]
  - [9, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 900, 1, 6, 10, 0]
  - [10, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 1000, 1, 6, 10, 0]
  - [11, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 1100, 1, 6, 10.01, 0.01]
  - [12, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 1200, 1, 6, 10, 0]
  - [13, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 1300, 1, 6, 10, 0]
  - [14, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 1400, 2, 6, 10.01, 0.01]
  - [15, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 1500, 1, 6, 10, 0]
  - [16, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 1600, 1, 6, 10, 0]
  - [17, 0.0006252150377478516, 6.253622368474029e-06, 6.220796458821609e-05, 0, 1787, 1, 6, 10, 0]
  - [18, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 1800, 1, 6, 10, 0]
  - [19, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 1900, 1, 6, 10, 0]
  - [20, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2000, 1, 6, 10, 0]
  - [21, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2100, 1, 6, 10, 0]
  - [22, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2200, 1, 6, 10, 0]
  - [23, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2300, 2, 6, 10, 0]
  - [24, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2400, 1, 6, 10, 0]
  - [25, 0.0006252150377478516, 6.253596025387224e-06, 6.220796717464367e-05, 0, 2500, 1, 6, 10, 0]
  - [26, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2600, 1, 6, 10, 0]
  - [27, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2700, 2, 6, 10, 0]
  - [28, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2800, 3, 6, 10, 0]
  - [29, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2900, 5, 6, 10, 0]
  - [30, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3000, 1, 6, 10, 0]
  - [31, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3100, 2, 6, 10, 0]
  - [32, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3200, 2, 6, 10, 0]
  - [33, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3300, 1, 6, 10.01, 0.01]
  - [34, 0.0006252150377478516, 1.2504300754957034e-05, 8.75301052846991e-05, 0, 3400, 1, 6, 10, 0]
  - [35, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3500, 2, 6, 10, 0]
  - [36, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3600, 1, 6, 10, 0]
  - [37, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3700, 1, 6, 10, 0]
  - [38, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3800, 1, 6, 10, 0]
  - [39, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3900, 1, 6, 10, 0]
  - [40, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 4000, 2, 6, 10.01, 0.01]
  - [41, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 4100, 3, 6, 10, 0]
  - [42, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 4200, 1, 6, 10, 0]
  - [43, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 4300, 2, 6, 10, 0]
  - [44, 0.0006252150377478516, 6.252158426034391e-06, 6.220810999606671e-05, 0, 4400, 1, 6, 10, 0]
  - [45, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 4500, 1, 6, 10, 0]
  - [46, 0.0006252150377478516, 6.252150377526169e-06, 6.220811080492041e-05, 0, 4600, 2, 6, 10, 0]
  - [47, 0.0006252150377478516, 6.252150377478588e-06, 6.220811080492529e-05, 0, 4700, 1, 6, 10, 0]
  - [48, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 4800, 2, 6, 10, 0]
  - [49, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 4900, 3, 6, 10, 0]
  - [50, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5000, 1, 6, 10, 0]
  - [51, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5100, 1, 6, 10, 0]
  - [52, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5200, 2, 6, 10.01, 0.01]
  - [53, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5300, 3, 6, 10, 0]
  - [54, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5400, 3, 6, 10, 0]
  - [55, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5500, 2, 6, 10, 0]
  - [56, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5600, 1, 6, 10.01, 0.01]
  - [57, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5700, 2, 6, 10, 0]
  - [58, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5800, 2, 6, 10, 0]
  - [59, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5900, 1, 6, 10, 0]
  - [60, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 6000, 2, 6, 10, 0]
  - [61, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 6100, 1, 6, 10, 0]
  - [62, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 6200, 1, 6, 10, 0]
  - [63, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 6300, 1, 6, 10, 0]
  - [64, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 6400, 1, 6, 10, 0]
  - [65, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 6500, 1, 6, 10, 0]
  - [66, 0.0006252150377478516, 6.25215037747885e-06, 6.220811080492525e-05, 0, 6600, 2, 6, 10.01, 0.01]
  - [67, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 6700, 1, 6, 10, 0]
  - [68, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 6800, 1, 6, 10, 0]
  - [69, 0.0006252150377478516, 6.252150505214618e-06, 6.220811079208727e-05, 0, 6900, 1, 6, 10, 0]
  - [70, 0.27145863207889986, 0.0027208384711664775, 0.02700923612866026, 0, 7029, 2, 6, 10, 0]
  - [71, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 7100, 1, 6, 10, 0]
  - [72, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 7200, 2, 6, 10, 0]
  - [73, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 7300, 3, 6, 10, 0]
  - [74, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 7400, 1, 6, 10, 0]
  - [75, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 7500, 1, 6, 10, 0]
  - [76, 0.27145863207889986, 0.0027145863254628465, 0.02700979286079551, 0, 7600, 2, 6, 10, 0]
  - [77, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 7700, 2, 6, 10, 0]
  - [78, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 7800, 4, 6, 10, 0]
  - [79, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 7900, 2, 6, 10, 0]
  - [80, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8000, 2, 6, 10, 0]
  - [81, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8100, 2, 6, 10, 0]
  - [82, 0.27145863207889986, 0.0027145863207889993, 0.027009792861265366, 0, 8200, 1, 6, 10.01, 0.01]
  - [83, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8300, 1, 6, 10, 0]
  - [84, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8400, 1, 6, 10, 0]
  - [85, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8500, 2, 6, 10, 0]
  - [86, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8600, 1, 6, 10, 0]
  - [87, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8700, 1, 6, 10, 0]
  - [88, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8800, 1, 6, 10, 0]
  - [89, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8900, 1, 6, 10, 0]
  - [90, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9000, 2, 6, 10, 0]
  - [91, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9100, 1, 6, 10, 0]
  - [92, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9200, 2, 6, 10, 0]
  - [93, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9300, 1, 6, 10, 0]
  - [94, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9400, 1, 6, 10.01, 0.01]
  - [95, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9500, 1, 6, 10, 0]
  - [96, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9600, 3, 6, 10, 0]
  - [97, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9700, 2, 6, 10, 0]
  - [98, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9800, 2, 6, 10, 0]
# checksum fnv1a64 056a77ba71f67abe
