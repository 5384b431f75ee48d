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

rng: 3394816368385690524 574982216078394060 8495085556175622339 2940880640142023462 12471590565653046438 43715650712294501 12483823966587746105 15312083392505863323 10513764835531274571 13614852586296634040 11596580008069718807 12060762238207247647 10764673746578271976 11187217800512341526 826230333289605380 15106115772220751228 9850044789792052596 6405853405454543824 14717110313211876957 11285653002899209266 1048723209458626405 5747660452965635891 15755861018419273025 6957221519881274048 16962846424410585966 8051433878527090178 6548547309886471379 1009248215629651460 9759474669970190809 6381894733715665623 4526566884683900788 7427902331296608281 13151528368461614659 7486552608128179382 440091812842977381 9331966362272521661 10174100199347863972 5698858091816953102 6166923948799596745 5398798246325087144 14939547500451358753 14765262570683255458 11181188526255014400 10544460214290439130 12735787131491593515 14478222446994729661 6226785120792640771 10077467858026071880 17289061463172891951 10000174885813512289 3708121713695854718 10068614987648730880 2591387030206560323 13289218825124908672 3131975861855115044 11745420592676606739 13222069577134178 15147715192856794263 17434435524077294180 7048622932145521821 18097766686709715539 8444555563628626181 12253145600682463505 16597734988567168923 14761917957091197083 11000833817291752412 3133999889042420607 8713911521651795615 5267130961218435421 16421748125326499766 10454654633958548602 18309232797180486239 1909438650394779465 14250240822014431194 12736959165771211974 18097184863175047795 669779581883733898 12137907139846474582 16666547007844447408 13576918149365890948 5546070709384818042 7222708737258360614 2620815808875715747 8160297999974927194 5791215162674822871 16096666921111303952 9108962842820128478 16792226879194039414 4782799730856813703 15881901046376643468 13172820681397194286 2038694696962834632 5709262335086861426 5947813600955851527 2037657060785412455 6278125810279665454 13002778651586510997 16451163813852555227 16766091714231145823 8802639422912502604 8621924994880691811 10644142833598362292 17168581458647125099 2518572118305563718 11991690356729775521 7151092501444946898 10813476888161002604 10259202760173427713 10297062839821622697 1618938630632594133 16490873140862128463 7213589960347344050 476756422264629571 18196286995099215444 10391603129788947396 9875783264071204754 15215257686386571856 13943739909259594842 8621139083417185733 1563900499486683332 7281448080343223385 11421459608080673741 15885268996779277144 2084659096619373216 7581450004649905626 4594616299081574669 3825598070933454195 6654338391271103930 3123859433005077269 8969515003061652013 12734883670413904294 6741508588478360270 14402442601542401161 13570706231237483836 15294783668878026370 2270260149160553546 9449155415360234295 13248658206287759144 3679697693182635316 13225943762762617633 13839646934980770719 2466040340496782076 13691873879342595976 6649787853233008972 3395845183376108933 16075130122618138375 18416005045176297824 14047672965490783631 4687242044821438947 7613552613010686883 6388413616673207684 12425024316560167213 10235866598983718183 8795892240556229812 18268182406978257369 5233322063653058118 13568819405120603567 1841392961179184389 7982386870735412633 12899878073183912915 770780135118275758 11722737687564098194 13978382373960873051 17842924586926861732 2863709140218206079 16179512109083051903 11490983068724644827 13464562467320296557 7547289017281163040 17486929995483042905 11005919722864727788 11572995249704345127 40262563157851744 9004346832979100011 63943773754430568 11475891786932423123 7868828273664817879 2642796821540611345 3861746615584045587 1175206434041786885 10006367782851820722 7979750429994023187 6282919462915779532 2745932540201090464 10920398695267020660 18416201292211408151 15949220146850455288 11992459883204896355 16623208873252222974 7981668656769119708 8034266324205383454 14044636831675447134 16732453968948362449 10136360940305028133 14976093218808322280 17130185254813924072 7457234288934214411 917132555437751278 8431384894849569394 13734378668872375850 7764491089971263112 3641134682885746897 14118534562296076078 9083004266024782546 14697358818220979337 6848466660837267633 18196085021994538746 3775942843819793909 687322596816391319 611417476222712996 1211418848312725151 7596832474801961675 7058859628243728782 17859043555294093490 6847292092695659034 13114810145669465140 9931799293131453657 5529172613404617527 10969670522304300777 5109468676108149103 13607518058222006612 9693952222890998649 10085856094206949433 13362951872834744658 1926349018161998767 15924737874627365352 9017126023900295584 16637145706914223121 10848054382334174305 2499219530513466210 3485256085736199497 3104124205798771732 18099887833852822694 16772212436384501364 8647606949012717771 8290608011966876826 11076178546154215265 11503183956150392440 1141428359797056989 16422920399382666836 5452543374827709143 7940355782319552287 15473093123530729367 10972463229671477661 16743434802286355586 2180128663134686923 2299620491739222668 8126932119609591922 12696249053749795746 8810329780028425817 14226546867703296876 14877125633601541394 1360883221792872757 9191070314680407710 12301308178140613450 2650184343850838232 3180938546494539967 2126780903473210002 14766086454625787522 14476321930452956471 2495528595835354622 3517733122631862086 11302640672819654122 3397024679170801385 13948323535689787881 702918370069931452 2286254836241826077 5479038727361823733 9533654260984168329 12967492117976271563 7541721145394818361 15766640563240978137 9710952226307559604 7943390658005885211 5726018125675084799 16056244398252911741 8664356897955499828 9287019622832032019 367688239309166112 2590794932728008658 13280608324495417359 6134644815828508185 9867511358472598103 8338134948691382255 18429844606858110943 5152466549522259114 6545135033065471054 5906085905447211840 4192359974205556022 7698744392242228065 18099068359355717659 15472555726853554965 17190329230889739321 1426790118432786316 10047547057667704656 1642672093782444873 7925622176834056513 15930619156734965033 16589963562342839457 6378912383496289147 2526491903729919143 11844295200610657271 12112810638151349114 4453947303417852801 4457684706716810537 13652199187622939531 17001508899422632638 9865572416530683305 8797867670589506016 6090996210671822308 17959645642963834702 6333772120570917768 52
next_genome_id: 10100
next_species_id: 37
threshold: 6
innovations:
  next_node: 11
  next_innovation: 18
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 10, 16], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [3, 8, 12], [4, 5, 4], [4, 6, 9], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17]]
  splits: [[0, 5, 7], [0, 6, 9], [1, 6, 10], [3, 5, 8]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7045042838315496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5073445755455563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12415538982824192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1571950817478958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4178627914460495, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15617371297371951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0849237664770546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1317339880677584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48280439061373004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.038422842968246274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2444986783787029, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2851180277907766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6778525616665123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4615559205677915, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1723166411670337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2613413913137506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3148183457917626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2066865887603364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.542532793446536, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3098344875576302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.145466776542295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.208769167945111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.490557633747549, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6517315632328393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.289811278548714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06486357279289223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.246513483778351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.962704220034489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7867653348682557, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.5201963272244879, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5137360821250958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35605802683949395, enabled: true}
      - {innovation: 16, source: 1, target: 10, weight: 1, enabled: true}
      - {innovation: 17, source: 10, target: 6, weight: 0.9919382803661769, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.832944090092878, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0849237664770546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4281449071706351, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4106811766708711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.893439391015912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.45718352484479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9935328105593483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2843892795205334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6935314008622053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.004773132732514, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6517315632328393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8982568684083105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5857598432405193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2066865887603364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.202125941646615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.962704220034489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2532334503211724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.145466776542295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38714204587441314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.135300464062976, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2833021373217268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0849237664770546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1317339880677584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48280439061373004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04151038643540879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13902703697515295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9433272210251097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6778525616665123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.566790551658745, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15490797145708501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0849237664770546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.043168152892301914, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2066865887603364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.448309631620486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.45718352484479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3298613089384901, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 0.2843892795205334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.248581318206613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.4126514405870103, enabled: true}
      - {innovation: 16, source: 1, target: 10, weight: 1, enabled: true}
      - {innovation: 17, source: 10, target: 6, weight: 0.7654509414417552, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9975099293147168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46122142445764086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9851580474297148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8508121750537689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5053847193252581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.180954232035098, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15490797145708501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0849237664770546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4281449071706351, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7245664118843972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.1636293637334285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.45718352484479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9935328105593483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9433272210251097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6935314008622053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.144698293288463, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15617371297371951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7436531687432195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3192265312726418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5681627678618866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3682621408458324, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15171087399267177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6286196386762389, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9877676511027564, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3100682656333304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.289811278548714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9523430124184544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2066865887603364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.448309631620486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.45718352484479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0716827729842121, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15171087399267177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47736503847835765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05415422503432517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.289811278548714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16902120130042908, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2066865887603364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.246513483778351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.962704220034489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.145466776542295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1978337910404149, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.135300464062976, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15617371297371951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4858442821613673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5857598432405193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0336783087558157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.246513483778351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.962704220034489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2444986783787029, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9433272210251097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6778525616665123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4615559205677915, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6517315632328393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.742575671904409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7045042838315496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3673709731937929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -7.491603852682874, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.216155967729767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9919382803661769, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.15171087399267177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6547396006873469, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4352305756219195, enabled: true}
      - {innovation: 16, source: 1, target: 10, weight: 1, enabled: true}
      - {innovation: 17, source: 10, target: 6, weight: 0.6607463582962023, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1723166411670337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.365659728970859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8555973104066283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.839918090291247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3098344875576302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8987505318188798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4753060589907312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.490557633747549, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6517315632328393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.239478877437846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7045042838315496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2066865887603364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.448309631620486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.216155967729767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9919382803661769, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.15171087399267177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5833157544293528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.144698293288463, enabled: true}
      - {innovation: 16, source: 1, target: 10, weight: 1, enabled: true}
      - {innovation: 17, source: 10, target: 6, weight: 0.9919382803661769, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27378576095117996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.968106347259651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9523430124184544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5073445755455563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.45718352484479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.242966877747303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5622307885073423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33494273245057515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3342142240192363, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1723166411670337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.003435102300324, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8555973104066283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8405899861538024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1165847939541742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49641972781548055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9851580474297148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9195980633343461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5053847193252581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.180954232035098, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7183501467202261, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.46077092114098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7859730819768798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5073445755455563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.45718352484479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.242966877747303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33494273245057515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0205651348509819, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.289811278548714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7045042838315496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2066865887603364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.448309631620486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5638972677569947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9919382803661769, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.6858527375983927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5358670827820531, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.144698293288463, enabled: true}
      - {innovation: 16, source: 1, target: 10, weight: 0.7441592183715114, enabled: true}
      - {innovation: 17, source: 10, target: 6, weight: 0.9919382803661769, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6517315632328393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.728025804325811, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7045042838315496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2066865887603364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.448309631620486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.216155967729767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3538835008374055, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.15171087399267177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49383164990649153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.144698293288463, enabled: true}
      - {innovation: 16, source: 1, target: 10, weight: 1, enabled: true}
      - {innovation: 17, source: 10, target: 6, weight: 0.4141190541781917, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.796528258111767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093263997925283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46122142445764086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.327800994652804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0074761000026933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9851580474297148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9433272210251097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6980308431937866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.144698293288463, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05415422503432517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.800146732863639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5891655332334486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2066865887603364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.202125941646615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.342314947536637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.145466776542295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9027427461109412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.135300464062976, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1723166411670337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7436531687432195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6397404773171919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.459387692730536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.818859734853129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9730421411353913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7622490190279245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15171087399267177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38714204587441314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9877676511027564, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3792877187899891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0420732654176843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2152646348971567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9397269530984821, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3640158833457713, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9851580474297148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6282304501397515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5053847193252581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.180954232035098, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1723166411670337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2613413913137506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8555973104066283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913169085780662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3098344875576302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4950922013963669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7289661219045198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.490557633747549, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3100682656333304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.839955210655571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0420732654176843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46122142445764086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.45718352484479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9851580474297148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10826284356040605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33494273245057515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.827864394747396, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15617371297371951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2313720047799395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1317339880677584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48280439061373004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.038422842968246274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2444986783787029, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9433272210251097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7094580358476337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.980610875021501, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18942016998912975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0849237664770546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4281449071706351, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9914516044126167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.962065928655071, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.45718352484479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2903276467127316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9433272210251097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6980308431937866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.004773132732514, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05415422503432517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8982568684083105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1061707782603776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2066865887603364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.202125941646615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9792128178180326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34702958683312457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9027427461109412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.135300464062976, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2126378064936023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.46077092114098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.991086837767045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4602843614931373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.88835072288806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.45718352484479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7421387068253007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6286196386762389, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.289811278548714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7045042838315496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2066865887603364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.942337534423848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9919382803661769, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.12415538982824192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1571950817478958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4178627914460495, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.284213659680844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6445489478667188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04951021642990727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023988694787630438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2000063729108601, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.917425657669432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9876604460020346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.191310936863311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3995961679675115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9607475401557438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43028434750260836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.047217375422445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3679466686522268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.699358225609314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44693661749419045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782835948515194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.01120558491815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6912662769425553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.463058888010951, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.327423479060889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2375059933007293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2787961908296621, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5626752002441666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.191310936863311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2112422160277125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1212967825319589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3007115038584137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43028434750260836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.8004044165996063, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.232815551260658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.125568876786387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3995961679675115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7001639672685873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023988694787630438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2066551984134444, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.074797559810064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6084690733313123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023988694787630438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.17773608165221, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4094642488877214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5339494453940279, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30894561482267996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.035475214864264, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.1615514699238805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8405719625478405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8268151440028985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35447119834086455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.021353849439118, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.3304532022462885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9657237995978067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13838382122738635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3076079680665305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9569130788882425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.01120558491815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6912662769425553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.044077820750842, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.327423479060889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2375059933007293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4094642488877214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7994100614761619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.41399884610626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.814623692046684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44693661749419045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0855062915570202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29273979870445643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4320807802406597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31351429416726173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.5249662692927295, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.17773608165221, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2345046717914108, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5695766949390455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.901265058221804, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 6.331956957017657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2375059933007293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.191310936863311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3995961679675115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43028434750260836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.17773608165221, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2375059933007293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.191310936863311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3995961679675115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2801960506425363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6040217383781802, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.287114639292307, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.41399884610626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0886117134979414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.814623692046684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44693661749419045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.191310936863311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8199069830548766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43028434750260836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.722221261897666, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.384232747618676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5543228156856557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5089794114641191, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.072818566432202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22717394169439836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4161078751778377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.01120558491815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6912662769425553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.044077820750842, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.247621454029684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.298937002379956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14116793915564974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8680739061284515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5951934271401832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.5795818188813655, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.9391492949725317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.699358225609314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2615662777494994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4094642488877214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4325129414279463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4392219248008002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5759922073149747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.237901701320489, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.047217375422445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3265534571311894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.131475625227611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1653179052160088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8166887522341733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2624070324538639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4392219248008002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8676605302827337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.403842401423844, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.583907820060822, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6445489478667188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04951021642990727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0860307143141799, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.057713543967859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2444429479392007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9585347114420639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5923148168740814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8150946896447935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9526596186671494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22983124326003646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.151874481851281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5923148168740814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.032261241671203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8508121750537689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19921275395591415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.295600358662712, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8178667481344024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6445489478667188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5714072370738492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04951021642990727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023988694787630438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.057713543967859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3995961679675115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30894561482267996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9595120692943446, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.41399884610626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44693661749419045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6445489478667188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899726693756325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023988694787630438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4849816759627379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2375059933007293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7243287452007023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4565075735174111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0526545684083146, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07697894523308157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.047217375422445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.699358225609314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5923148168740814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1008709562642438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.032261241671203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16623174014954922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1485134447989644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5951934271401832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.403842401423844, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.327423479060889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2373011948063994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2531767781731701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47948916980775325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0584601245112992, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8398697220229709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04951021642990727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7062382655187849, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.047217375422445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3265534571311894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.087203371238106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1653179052160088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1008709562642438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6286710482564095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4392219248008002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5951934271401832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.403842401423844, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.41399884610626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9702776655210634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.699358225609314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44693661749419045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0749987718786054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7019059484864977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7510070237707323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.01120558491815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6912662769425553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.448067104255591, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.057713543967859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.615081283357676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.032674779949296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3995961679675115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5094110540433439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0869614236632534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2319352133946575, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5218844701948426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.278397854485912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3995961679675115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023988694787630438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.021353849439118, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.17773608165221, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4579067687066731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3487895605770395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4298251402255918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4094642488877214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6875526886058404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023988694787630438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6031822608876283, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.057713543967859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.309015873382487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21206718429315474, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3995961679675115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5759749871032062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30894561482267996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.082411686847542, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.057713543967859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5529136047088108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1653179052160088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2130435511087807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10167859500299803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30894561482267996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.021353849439118, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.327423479060889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2375059933007293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7991921927179888, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.191310936863311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3995961679675115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43028434750260836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.158098680797714, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.247621454029684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3546161203595433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.814623692046684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44693661749419045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29273979870445643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0077469627672022146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5951934271401832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.722221261897666, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.247621454029684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3416471055257424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.699358225609314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4237766885824923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.768825096740435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4392219248008002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5951934271401832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.5795818188813655, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.17773608165221, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7154765053204115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.548720808328361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4727865575436336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6795622065012753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023988694787630438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.113620496482483, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.057713543967859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3546161203595433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31141962327807093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5923148168740814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059653115009268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6917782505040458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9806034570033936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05548055416065123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5357696098159412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.722221261897666, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.530349532907443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4418076584902435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.009956689237229921, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49065719333934293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7660912916335176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6243808000825317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6866327995534407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5221255491604586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.656020713282529, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6670359521573526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4854917456357306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3167158001500219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.672354788981323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.83597277154609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.302172832358532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.664574519034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9895222158795867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9555865144701876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.459016896898724, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.68784804398787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7084526298453246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15265613270938805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.590832666011851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1690569505911188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3058166315626002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.843634554014047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1936954166506453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08093244639528796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7532222995101838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9520858208594247, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8506119562651218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.021948234658578647, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7757277743260302, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.747507407299581, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9222393906420483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0380795327277146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5031678405099287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13961766874836185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7384647996392086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.163093938791331, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0507017282040287, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.761864917026992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.821144102981541, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5007301954072978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.748221995620459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8408199767843675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.048134299752789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.693775402906239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5198651474166828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7148964483695939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.626752645710829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.381880278851388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21712961591602697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.437788348960404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.282293907406251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.818660255207926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.020934556194181164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.036747251057017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2438443641196775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1436208135844161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1678524367049083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4320918701807215, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.262482945168145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3234861756986867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.303640785671103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.349319096148454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5335884984355799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.6769820176196575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.538758164403043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0146259119637449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3448697732262394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9343834664964468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.30483191337228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3641760652192586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6690273186629367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6145495529017576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.869078176780591, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.477586982316752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5457893787664421, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.520478312510805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7679339149742738, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4714979396677137, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5439963793901608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.765060626161841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6072140906903998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4752599950537473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3780291877786295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072054646475175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7700561338105962, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 2
    created: 0
    members: [10001, 10002, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10089]
    representative:
      id: 9938
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.07736296617890481, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.0849237664770546, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.400217820819675, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.939129481021572, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -5.535424084589809, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9634161250166633, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.145466776542295, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.4463533525088588, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.1644864693938985, enabled: true}
  - id: 34
    best_fitness: 10
    last_improved: 97
    created: 91
    members: [10022, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10080, 10083]
    representative:
      id: 9983
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 5.327423479060889, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.2375059933007293, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9288896256325487, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8531251339566046, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.191310936863311, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3995961679675115, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5712857407191934, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3612150020754128, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.43028434750260836, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.733001485898409, enabled: true}
  - id: 36
    best_fitness: 3.8456994772410447
    last_improved: 99
    created: 99
    members: [10000, 10003, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10081, 10082, 10084, 10085, 10086, 10087, 10088, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9939
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.976228961854196, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.6637543312343945, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.46713277552128396, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.022905695826600306, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -5.946693540211601, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.21620286594913402, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.9353860414769763, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.38384131501544994, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1571950817478958, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.4178627914460495, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 295
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5155414545628783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.009808637943521437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1016384220679124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8788373738018214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.851510591790235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6179105740644095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27599831724619783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7478075604846486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26386186132362854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7453592538727261, enabled: true}
history:
  - [0, 0.6334351852122491, 0.006334351852122491, 0.06302600515074928, 0, 66, 1, 6, 10, 0]
  - [1, 5.359560024351362, 0.1882285612578672, 0.7513513335093398, 0, 183, 1, 6, 10, 0]
  - [2, 10, 0.6706969589873911, 1.6609529014722824, 0, 295, 1, 6, 10, 0]
  - [3, 10, 1.3225148312041437, 2.2598700125795896, 0, 300, 1, 6, 10, 0]
  - [4, 10, 1.4139352663056632, 1.9841763936872199, 0, 400, 1, 6, 10, 0]
  - [5, 10, 1.6423644772905004, 2.236300993999647, 0, 500, 1, 6, 10, 0]
  - [6, 10, 1.4539589147333727, 2.1726156562572005, 0, 600, 2, 6, 10, 0]
  - [7, 10, 2.1525132978245427, 2.673932486825255, 0, 700, 1, 6, 10.01, 0.01]
  - [8, 10, 1.4517662186764284, 2.405616148249253, 0, 800, 1, 6, 10.09, 0.07]
  - [9, 10, 1.7330806109527808, 2.4560343712781436, 0, 900, 2, 6, 10.11, 0.09]
  - [10, 10, 2.1878139209311223, 2.696883757285832, 0, 1000, 1, 6, 10.08, 0.08]
  - [11, 10, 1.7890364180312142, 2.3580072841885538, 0, 1100, 1, 6, 10.08, 0.08]
  - [12, 10, 1.9510197375366443, 2.6864239979841593, 0, 1200, 1, 6, 10.08, 0.09]
  - [13, 10, 2.424389794180118, 3.116455424822598, 0, 1300, 1, 6, 9.84, 0]
  - [14, 10, 2.5209034882071184, 2.8966818575637836, 0, 1400, 1, 6, 9.84, 0]
  - [15, 10, 2.31842680260887, 2.896319780930359, 0, 1500, 1, 6, 9.75, 0]
  - [16, 10, 2.2106299566991936, 2.8404258194313763, 0, 1600, 1, 6, 9.78, 0]
  - [17, 10, 2.768658807392401, 3.3280915423557995, 0, 1700, 1, 6, 9.69, 0]
  - [18, 10, 2.100939208926748, 2.922945568475388, 0, 1800, 1, 6, 9.78, 0]
  - [19, 10, 2.472397304892678, 3.081161282349664, 0, 1900, 1, 6, 9.83, 0]
  - [20, 10, 2.7182553251017545, 3.214580671798142, 0, 2000, 1, 6, 9.77, 0]
  - [21, 10, 1.7058945809132289, 2.3043213988475677, 0, 2100, 1, 6, 9.82, 0]
  - [22, 10, 2.1682760212161862, 2.6362909058367534, 0, 2200, 1, 6, 9.8, 0]
  - [23, 10, 2.500467054940346, 2.9260811293203597, 0, 2300, 1, 6, 9.72, 0]
  - [24, 10, 2.993042341537205, 3.2875577955001316, 0, 2400, 2, 6, 9.69, 0]
  - [25, 10, 1.8898690665460212, 2.6066226462916102, 0, 2500, 1, 6, 9.83, 0]
  - [26, 10, 1.9755899821625675, 2.699851639776721, 0, 2600, 1, 6, 9.93, 0]
  - [27, 10, 2.293467178703827, 2.662009382370376, 0, 2700, 1, 6, 9.93, 0]
  - [28, 10, 2.2455962751585066, 2.5621480090784554, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 2.4488930397498874, 2.8735563044871406, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 2.3560564725701805, 2.8522521678882513, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 2.8035592634805897, 3.1519563497106686, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 2.4151733320295854, 2.5310815996555194, 0, 3200, 2, 6, 10, 0]
  - [33, 10, 2.1774475216518794, 2.594184953342178, 0, 3300, 2, 6, 10, 0]
  - [34, 10, 2.5846249944017843, 2.682214650195261, 0, 3400, 2, 6, 10, 0]
  - [35, 10, 2.294811326739668, 2.8461700150286138, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 2.649241287417354, 3.1489401135383583, 0, 3600, 3, 6, 10, 0]
  - [37, 10, 2.3134351885244615, 3.0146659693498785, 0, 3700, 2, 6, 10, 0]
  - [38, 10, 2.268874932459534, 2.9404430542024427, 0, 3800, 3, 6, 10, 0]
  - [39, 10, 2.763824963592585, 3.1368793705925406, 0, 3900, 3, 6, 10, 0]
  - [40, 10, 2.5904637651979443, 3.0075276860648246, 0, 4000, 3, 6, 10, 0]
  - [41, 10, 2.559060293460468, 3.343964928416085, 0, 4100, 3, 6, 10, 0]
  - [42, 10, 2.832865387237131, 3.250903325947712, 0, 4200, 3, 6, 10, 0]
  - [43, 10, 3.498697116836486, 3.5725189479186104, 0, 4300, 3, 6, 10, 0]
  - [44, 10, 3.3700611223256773, 3.4954768723421314, 0, 4400, 2, 6, 10, 0]
  - [45, 10, 3.2320200019571352, 3.367427088112292, 0, 4500, 3, 6, 10, 0]
  - [46, 10, 3.9109889663360695, 3.7785379568204243, 0, 4600, 3, 6, 10, 0]
  - [47, 10, 3.5503844743259303, 3.458436130014772, 0, 4700, 3, 6, 10, 0]
  - [48, 10, 3.1411831377513164, 3.281463428886512, 0, 4800, 3, 6, 10, 0]
  - [49, 10, 2.871686079543553, 2.7529441865077287, 0, 4900, 4, 6, 10, 0]
  - [50, 10, 2.5206741127839662, 2.8389886387598264, 0, 5000, 6, 6, 10, 0]
  - [51, 10, 2.70615428516834, 3.0362941141253996, 0, 5100, 3, 6, 10, 0]
  - [52, 10, 2.240973806548707, 2.5994236383592537, 0, 5200, 4, 6, 10, 0]
  - [53, 10, 2.1230519847022973, 2.543419272238325, 0, 5300, 6, 6, 10, 0]
  - [54, 10, 2.543942300019745, 2.926760547435309, 0, 5400, 5, 6, 10, 0]
  - [55, 10, 3.0849882629275722, 3.3510508774465504, 0, 5500, 5, 6, 10, 0]
  - [56, 10, 2.882051305653527, 3.3583436558782642, 0, 5600, 3, 6, 10, 0]
  - [57, 10, 2.8112159797147207, 2.653417854957226, 0, 5700, 4, 6, 10, 0]
  - [58, 10, 3.321282120912972, 3.20270978194087, 0, 5800, 3, 6, 10, 0]
  - [59, 10, 3.040338786846017, 3.4422788291033224, 0, 5900, 3, 6, 10.01, 0.01]
  - [60, 10, 2.6915176806266943, 3.2172983942611597, 0, 6000, 2, 6, 9.94, 0.03]
  - [61, 10, 3.1714205911326214, 3.1915660388576654, 0, 6100, 3, 6, 9.89, 0]
  - [62, 10, 2.741078411688773, 3.0191649618209944, 0, 6200, 3, 6, 10, 0]
  - [63, 10, 3.07960345751949, 3.172035744368534, 0, 6300, 3, 6, 10.01, 0.01]
  - [64, 10, 3.37348882426463, 3.6760714241297117, 0, 6400, 4, 6, 10.01, 0.01]
  - [65, 10, 4.020231189278518, 3.6748015327728956, 0, 6500, 4, 6, 10, 0]
  - [66, 10, 4.372401752210654, 3.9043210542733764, 0, 6600, 4, 6, 10, 0]
  - [67, 10, 4.792076954583411, 4.174798612689748, 0, 6700, 4, 6, 10, 0]
  - [68, 10, 3.5109348401529195, 3.448858234012021, 0, 6800, 3, 6, 10, 0]
  - [69, 10, 3.5503152660446036, 3.5695455024347935, 0, 6900, 4, 6, 10, 0]
  - [70, 10, 3.927697995780777, 3.688763840088696, 0, 7000, 3, 6, 10, 0]
  - [71, 10, 3.7181771277570412, 3.8524362907558762, 0, 7100, 3, 6, 10, 0]
  - [72, 10, 3.313098534330949, 3.7327419266209474, 0, 7200, 3, 6, 10, 0]
  - [73, 10, 4.327103377607792, 4.050475970480878, 0, 7300, 4, 6, 10, 0]
  - [74, 10, 3.667265853325469, 3.7883692785407455, 0, 7400, 5, 6, 10, 0]
  - [75, 10, 3.374211681147117, 3.5901156952459528, 0, 7500, 3, 6, 10, 0]
  - [76, 10, 3.368423440302604, 3.832064371906193, 0, 7600, 4, 6, 10, 0]
  - [77, 10, 3.7745212138604813, 3.8363793459345876, 0, 7700, 3, 6, 10, 0]
  - [78, 10, 4.268407092803471, 3.895383076520285, 0, 7800, 3, 6, 10, 0]
  - [79, 10, 3.8115903865371727, 3.834616948851549, 0, 7900, 3, 6, 10, 0]
  - [80, 10, 3.9718200570735536, 4.049857813864181, 0, 8000, 3, 6, 10, 0]
  - [81, 10, 4.35615281756613, 3.846283226080762, 0, 8100, 4, 6, 10, 0]
  - [82, 10, 3.9955840773882687, 3.9563449662017587, 0, 8200, 4, 6, 10, 0]
  - [83, 10, 4.089145864150076, 3.8773973075582604, 0, 8300, 4, 6, 10.01, 0.01]
  - [84, 10, 3.9804011389979728, 3.6550538354906075, 0, 8400, 3, 6, 10, 0]
  - [85, 10, 4.235274659700477, 3.7328710830306204, 0, 8500, 3, 6, 10, 0]
  - [86, 10, 3.7183705820115223, 3.588241030835953, 0, 8600, 1, 6, 10, 0]
  - [87, 10, 3.4862973024808057, 3.5482129936944156, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 3.8790672591501827, 3.8891824168129383, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 3.482426437602772, 3.6782151310723528, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 3.57353019807685, 3.4712737594641507, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 3.459435264021568, 3.5756146458087468, 0, 9100, 2, 6, 10, 0]
  - [92, 10, 3.195495150828255, 3.249884093728616, 0, 9200, 2, 6, 10, 0]
  - [93, 10, 3.1112905175234236, 3.4128235647940595, 0, 9300, 2, 6, 10.01, 0.01]
  - [94, 10, 3.6547353823627735, 3.4288222538042654, 0, 9400, 2, 6, 10, 0]
  - [95, 10, 2.438115715583688, 2.859970104051883, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 3.078068154753274, 3.461693209584291, 0, 9600, 3, 6, 10, 0]
  - [97, 10, 3.427828064399656, 3.2971976813458705, 0, 9700, 3, 6, 10, 0]
  - [98, 10, 3.290470353222823, 3.3153637851979165, 0, 9800, 2, 6, 10, 0]
  - [99, 10, 3.475322391155612, 3.1045949760784963, 0, 9900, 3, 6, 10.01, 0.01]
# checksum fnv1a64 9ceb9f48627d39c0
