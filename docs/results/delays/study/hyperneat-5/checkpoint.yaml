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

rng: 6050162767180790052 14628379705288280668 11535596239640452326 9173672343391160409 1692294630787850532 4335187365560079964 8113659661278670416 4491742376577493112 17280615117478822828 5765961815606237060 5824702059772836604 15118416423926818525 15109601015460276586 4997553341209656181 778576718673926135 15694914496962143513 16408792257049508951 17319711152853696356 18122748963885948829 8420141346807373195 15313829555568839431 2321771005385206134 439223707051504825 10979739782684345468 6788857837085917075 12121272744240198898 5871790516173285007 14022184752806716828 8665736119150396321 2673583223405543853 13157283257386273742 17620853577813787795 636182245981541685 3119819960860084702 7043500158586574527 5920338216272196335 14900818147008649351 11712741483046892847 7500313760393308644 8172337169208017915 7964188366425327113 7496153420940125968 10775434100261919238 11026528048300758568 7864482375790545440 16505215036349239695 12944554438736073660 3792496141333072878 7821997117830519942 12497122098320375974 9819148046673287865 3572170469009460499 11220404178473064137 2591345710549801090 6217376747035947415 7924682537754642611 1896985137198999107 2237598213154738816 17216374317888252701 2006223652065392308 7304135062325528574 1231343911119284499 11704498610190288459 5100673185519268582 18007993915905235437 12457614515832866694 9129420662250768987 2904855650684892635 14741482352811816695 4614385156089035840 9838496068349578859 10134993547491030614 15963941335379130568 296347932329219606 6586344005680803214 12804159881398774476 9191237705841157844 3056677366399283023 1972009361946733156 15670442276254056905 12136038689189818149 6255715773122845338 15190513063552236986 14623688191108547741 4013860574107639231 7710902956379720983 5701952097368040273 7690519951120106317 2811854705304269452 15205843204079662173 5908048037563782705 3793170084340847036 17946831911402181901 17647343300045740541 7073282481632127270 15332019095963087784 13157238680331067880 4690662928003576857 12440764224665327764 15486262879815847817 10785238404531748481 15657702484254988888 8697602172628681346 9007714036880721478 2720267864115766702 13606192727862733227 459105024914286047 7678545281590766859 449489347558386832 10177864915777525656 8449004652045101821 12331353347757371098 7358281143926090979 10972662145118249202 12066775452265472460 7926091200671173066 12410855156451361237 14417830355672942014 9111536058865378701 7018765728135288291 632665475254002523 18038307087764626158 8228300471621605398 6489314166618026482 16320917651626411220 5346363601357239184 17194488121110975215 10218667689655032403 10050668858825355259 1041668928058252127 10792827029960897895 6931185166742285347 16500190541390327409 15085582867660567713 11144997368741470533 18087980499156741350 624246688121112317 10383100779894864533 17295938545786993560 9714694437847295348 17159305117097904450 11864120922100578579 17693979990265615410 16414066796078141802 12154633580067538733 6760492715028288788 13258881922563830726 5993881940278255249 12222409216256809130 1632604784942554584 8655707704981980891 3975871955733350614 2464395400661342215 8329813834171482519 318205372893434606 7198145119348593011 12384258962620304883 16457372739238899375 6469242476554590197 16192003949310619747 14422414742406531978 7607130059980955188 7322981403132337100 785779054796207710 3267873220308395973 7904673472031308519 14877342237490605680 6762795195370325622 3986357922558064655 7321250015850570211 8077472343876969008 14148761771102985085 5301131567710251967 3450052781798926819 4421982980405996501 2730035550102709200 12393408607106714690 13682966702585711210 8820208139898304725 5595144893759979551 15449119160426569985 14055239588538086114 4774648836555087553 15362099631350993983 10985976758377362585 18127282979366828384 11325272674043008179 3913938899486881657 4701318739066053288 14398657148167944333 1206875333960323258 10277315559696982265 67021592140723716 17108451611067465493 11742667643737548001 13792771521711491515 10265268526754585128 1844152187161793656 512166663569633968 13344305942200081899 10925142083441439193 17745348719752846095 11997688265913071791 11767176557652590216 9408878260205398560 16558360053823803766 632233490409273235 2719291180607559799 7169341357999098878 9750645535110771593 17072558859979059525 7604626544888403314 9225216692055294651 2002051754210039138 4913536907621624915 2951236959608780850 9002441149915579955 16439995781450407032 11170734888173233140 13283636773314326730 16667010220577161395 14898656821974935908 18326568392308652278 8821363438533757730 6721846643315420589 14584278120606775413 15225302595642788400 7146841349917181804 12907260352944114065 8444940511928882867 11551057712324900595 12021383758993472059 12368379718289599548 1358558441553844482 15993308121404252652 10066382175995970373 6889690651230162882 5963902010585530696 13871256937934243028 13787700955100134225 4423775830782506923 11859670968757826818 1676834308580800967 2130707190892648269 8618817038164137388 18051693107068465725 16320820487740777302 3053563823613670607 3470209294672289798 15235364805154038994 6303911393698594513 15223861281144851967 10606971460604482151 14675054665392117587 575974258025642142 7533722109300149979 9571125316587656778 15757167471083597542 9276586212061603564 581329908851660411 9892106236131732006 9560675015461829349 18121446699751995524 11536129275098145830 9647653016323941560 3244625514378830906 2991930340352540942 4022223888002455019 5067413147739520698 1826986057560292549 3374674322267967600 16413473708206997337 5907089050913516158 8617217026241978551 4225968362312386413 14656495974023011267 66203128696945923 1483250774806688368 7303660168689035713 10825806621663096380 10247438429310516812 18048877177424454072 212453256679924471 14913354686331419833 6306574192558306752 7933061847133828744 4242764638386641849 12733008011689120420 2723766749655873425 351510167477467473 1892037626610340452 14492538801392116718 175613539840769250 4921973157752923822 11603441710679537299 4060583684446880721 4936331269875809103 901407072356576903 12008433883473487606 539205518787351239 539039476094618576 13969025571923011229 10993652837099404513 1261218658465224034 3414937631235435144 14042283788381231896 156705298990329382 10817285464487882642 2450507048196316982 1067354173294508176 5575581314356993748 3882257477851508193 150
next_genome_id: 10100
next_species_id: 20
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [2, 9, 14], [2, 11, 18], [3, 5, 3], [3, 6, 8], [3, 7, 10], [4, 5, 4], [4, 6, 9], [4, 8, 12], [4, 12, 20], [7, 6, 11], [8, 5, 13], [9, 5, 15], [10, 6, 17], [11, 6, 19], [12, 6, 21]]
  splits: [[0, 6, 10], [2, 5, 9], [2, 6, 11], [3, 6, 7], [4, 5, 8], [4, 6, 12]]
genomes:
  - id: 10000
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
      - {innovation: 0, source: 0, target: 5, weight: -0.792272338171943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37379526600812024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8642530375087798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6737894682139336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43915506647755503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5127726136801696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9609056076051997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8740073956137504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0814016653226396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7702410656496469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3756192088048977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025336764519986836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5187886366016223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7787626727880169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49129526233561394, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5636274451779386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9478401562884329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41199813075049296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28502969639933634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4552993651039982, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31749243172626906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0504479641891436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03354709192087357, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5636274451779386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7673492411325551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41199813075049296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5567606686890954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35795427832051646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09685652310462765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2556884976441217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.948700806044031, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.959443679274999, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6447821471847637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4249843847190029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8394867720919363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32117051229164134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11512044105972226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.340747975902143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.792272338171943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1972762226968405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6169355954973224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7510795123017195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33915643379529886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4291295432567615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16972860982277194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09459606780780502, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24409943286153424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0011690266659465376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8386977082042155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27438688346967033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16758162590489434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2801581584350053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5954899558443205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33376302232187594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5313515770441706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7253848103284504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6269366168604347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3322038678026746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.329579489485074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5954899558443205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8925382711641237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4675667083005832, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19691684098491202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.350093641798693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12095794554876338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8736786414174408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31749243172626906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2847893270917975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5009111829436445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9656856536748712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21611311636157515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44003693791666104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0901048062318253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6430982027394716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9514325237796775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.350093641798693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4743431061448975, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2600821092900167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24252690296155954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03354709192087357, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6835320502188718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.350093641798693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7883957041777796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9644700854703407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5609085484866518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6534023233346131, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.005021609449504805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31749243172626906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3490651554962344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03354709192087357, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7605464773100312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11764000862743906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2390880518146146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4674076172257498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1475027711789951, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.891814828799372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7119820874173878, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8484060581038309, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0922765118919506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9656856536748712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9258115168629881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2235632669752491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9849840660036036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6430982027394716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4486525289170933, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0997377685718581, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8339632693490487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18816044805225524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4674076172257498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5375042703036217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6890341185280657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43915506647755503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7164766365848565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27180832562770707, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3372906319390363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8535602440605837, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5963975725014792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7510795123017195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7360285263594994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8736786414174408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.497362343734503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4486525289170933, enabled: true}
  - id: 10016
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
      - {innovation: 0, source: 0, target: 5, weight: -0.792272338171943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9573586626880536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0504213714146955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.62592856706732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17957645411057466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4749977212281071, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1133172126262677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3219276755365874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.792272338171943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.681123425194775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.698387756647812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0101536332995393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24264816119523314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0901048062318253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6792705854027303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13123596544268007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6051791709404517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6551478901908716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5491307785602618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6556982968081576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43915506647755503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0949799316475666, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5313515770441706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7131800826977632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2390880518146146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4707569059227551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.033587657946476224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41856136264935984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4590565041506271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03354709192087357, enabled: true}
  - id: 10020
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
      - {innovation: 0, source: 0, target: 5, weight: -0.2545605478552594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3761923448978144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1486391033530983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.439961154942766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.040212831983880815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4295540587342652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.012047732043946907, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0011690266659465376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7253848103284504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8783686608100523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1486391033530983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9725081578858936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9358506450719082, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5892918430207414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1416494504927939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5312276929363047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48206030008750134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1972762226968405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5638822915491568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7704048187096181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4999627120539071, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048951414127737625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5585132846454763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29505438121603095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4918799934629627, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8131730322543731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1336588048027971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6386674543397843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27438688346967033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16884824792383413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8853039555240145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11402525987073353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03616344568407151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33376302232187594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5636274451779386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9869695087251655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7673492411325551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41199813075049296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23220301033678692, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43105611389951776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09685652310462765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2556884976441217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3884014631780437, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41921246057977685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8818004748690665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6390168714942432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8410607848907447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3273058921690155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8394867720919363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6890341185280657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.688445444117908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.000044842364789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.004974854111959304, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7520391309820088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0117814221979367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4852250435149434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18816044805225524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4674076172257498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28805050569907714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9117655466925128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09970170967852904, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5176679233282866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7253848103284504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2390880518146146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.136695064047807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0169621960148805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5954899558443205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24252690296155954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16456722761954123, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0198348080447233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.702209440706901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7883957041777796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9644700854703407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12095794554876338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3615156957605893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.005021609449504805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31749243172626906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4590565041506271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4476691849413014, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1645603328998284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5043330820784067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7510795123017195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1679779209746599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8736786414174408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09436357753583918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7189491317401259, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26386859135051605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2390880518146146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1694943093485775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8755601808529279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5867314890170237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11512044105972226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1628144768930958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8301691817575816, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1645603328998284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26030505187780073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.214060957585697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.831315220643547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1679779209746599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.040212831983880815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24252690296155954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5149755501637467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6386674543397843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27438688346967033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0662458095452878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8499595750861806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7686307627288848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33376302232187594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.792272338171943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3924304390125324, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1972762226968405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1375851549378302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8336581926160593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0901048062318253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6792705854027303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6261807184324301, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4217373034225067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.909478326821116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4249843847190029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8755601808529279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7232776937753415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11512044105972226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1628144768930958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.389553772446294, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.027836412742289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.350093641798693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7883957041777796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9644700854703407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12095794554876338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6890341185280657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31749243172626906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4590565041506271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03354709192087357, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9514325237796775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5636274451779386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7883957041777796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9644700854703407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41199813075049296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28502969639933634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35795427832051646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31749243172626906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7845790959773828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03354709192087357, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5313515770441706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.081809919984555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1087536437107417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4249843847190029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44411631223295167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.738725596670379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5954899558443205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9065249385158233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8301691817575816, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0011690266659465376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7253848103284504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7552749964724326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41199813075049296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9725081578858936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35795427832051646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09685652310462765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2556884976441217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4486525289170933, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3394343927757639, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.00573526293801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1486391033530983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8394867720919363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6890341185280657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.040212831983880815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16972860982277194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0933975237608744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0210107522240257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08601003721902989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6153102765539339, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5502257683094391, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7124425058189003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2658550256273756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.194543307286239, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11231809128132908, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6708523634338346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7552749964724326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3322038678026746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9725081578858936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07324750371530286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.165758156586725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1416494504927939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.004974854111959304, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3875912933213352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0117814221979367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7690491329126256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18816044805225524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0729294638485716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7522544645939091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8531201480534888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3962650676880087, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9710398061015318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.081809919984555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2390880518146146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1694943093485775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8755601808529279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5954899558443205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1628144768930958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3432854404808142, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.681123425194775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1375851549378302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32117051229164134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1928107537065111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6792705854027303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4486525289170933, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9514325237796775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0117814221979367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2107099804533266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5533549209096158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4674076172257498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.044507081069851503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31749243172626906, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -0.4590565041506271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
      - {innovation: 18, source: 2, target: 11, weight: 1, enabled: true}
      - {innovation: 19, source: 11, target: 6, weight: 0.31749243172626906, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19900883528067065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.350093641798693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.081809919984555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.242856840944359, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12095794554876338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8755601808529279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10786927247789363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1628144768930958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03354709192087357, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.354852523595946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4217373034225067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1972762226968405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1375851549378302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8755601808529279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0901048062318253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6792705854027303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24409943286153424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37379526600812024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6118288605767965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46669257039135126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.162278369268843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5253666235242572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4912681586719692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20070266989125074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1628144768930958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1645603328998284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7510795123017195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1679779209746599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6844530906593042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5818935640611639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6597530805412757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8818004748690665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3645170793350302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4556444536651707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4165396476724441, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6890341185280657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.688445444117908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14417488549197305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8547682934997984, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5636274451779386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7673492411325551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6180359281221622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28502969639933634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35795427832051646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16870543529869872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2556884976441217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6441660048399875, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4958762129965346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2195669682065301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6386674543397843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8617553594711946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4674076172257498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06941665757901505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11347388643185286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5529232723752886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6238920080473305, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16749727030942696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.199248889786139, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6386674543397843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1375851549378302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4674076172257498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08714376018391956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0901048062318253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.137646391570878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0949799316475666, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.792272338171943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37379526600812024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.770663159866744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17882564737998385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21973844471118795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7350734511017321, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43915506647755503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29503179341914243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0983151751406526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.350093641798693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7883957041777796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9644700854703407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9066868594389491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4403663394959552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6890341185280657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.688445444117908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4590565041506271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11849149465299769, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13123596544268007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0117814221979367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1630595567785318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3250502239517935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4674076172257498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4042815529179138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12842132322665467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5242952247306867, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0949799316475666, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.354852523595946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8818004748690665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9410189028106328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.594889550862531, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4674076172257498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5233611466880337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6890341185280657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.688445444117908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8972224775407083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6246621047664216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6447821471847637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4249843847190029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44411631223295167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6890341185280657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5277351598112194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4477066484826253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1342050307585432, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5313515770441706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7253848103284504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.651608518097266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4249843847190029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06941665757901505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11347388643185286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8667814624674963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8301691817575816, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13123596544268007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0117814221979367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6386674543397843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5491307785602618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9336440207316543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08945769244723567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6556982968081576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8644689772553169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.137646391570878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0949799316475666, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8818004748690665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6551005981197344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7609043310263903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4674076172257498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5097299695110644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11778436593960478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.688445444117908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3219276755365874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46850441759492434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5963975725014792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.651608518097266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4249843847190029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06941665757901505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11347388643185286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.224057120453598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8301691817575816, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5312276929363047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48206030008750134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1972762226968405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8321674431992567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4355616133218833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4999627120539071, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23730005839429544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2643666962226932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6029967409460526, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49129526233561394, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8952603060461677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5176679233282866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2553330105513165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0814016653226396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6660487764072576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8499595750861806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.528358354019842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.016004147633514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24252690296155954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16456722761954123, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1659563396891022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6424552686928138, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7673492411325551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18727680700627158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28502969639933634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1933783330961272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09685652310462765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3337347375814643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4486525289170933, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.023319843033264342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8410607848907447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4581315570647739, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24134593918960343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3111224627391025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.165758156586725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.004974854111959304, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.792272338171943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1544070449652435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.081809919984555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2390880518146146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1694943093485775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7733448487648642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3504457481264014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02552570914031116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7464627567719078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8372485099636194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6660487764072576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7522544645939091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025336764519986836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9382025401614917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4166488913876361, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0117814221979367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6516702012165542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5491307785602618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.642961705623819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9725081578858936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6556982968081576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0053281269468453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4398459408801537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0949799316475666, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8410607848907447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3322038678026746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8755601808529279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6912743655995994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7908157943514871, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3219276755365874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4111989635036606, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.25615984498915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4007098915264407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6660487764072576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3756192088048977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06530853547484317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9730205145924213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5627266786768589, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49129526233561394, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5931292380172319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0117814221979367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11764000862743906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06892976513317578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5634988022021105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11402525987073353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43915506647755503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33376302232187594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4157964879340077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8410607848907447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8289606546437105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24134593918960343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6012661154224177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.165758156586725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3219276755365874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.004974854111959304, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.25615984498915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0814016653226396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6857956910886628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3756192088048977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9730205145924213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2597038380807422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8301691817575816, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.354852523595946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4217373034225067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.321109134143276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2390880518146146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.162278369268843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7543757183292086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1362698109867144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13819515540480753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1628144768930958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4486525289170933, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.792272338171943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.683577817822513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06509380637626534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0412701446388146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43915506647755503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09146923538719814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.544195683204182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2390880518146146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8289606546437105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24134593918960343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2605763725648651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4620365034789884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1628144768930958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8301691817575816, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6337278313626706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1791218336127751, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.25615984498915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0814016653226396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6660487764072576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3756192088048977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025336764519986836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9730205145924213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32806836307087095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49129526233561394, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5313515770441706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2390880518146146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41199813075049296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8755601808529279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.60806111826297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5954899558443205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11664716489910731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8301691817575816, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5313515770441706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5874304045975497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11764000862743906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18816044805225524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0353632457877124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7522544645939091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5954899558443205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7306574913577211, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9514325237796775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3772848464517642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9644700854703407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13490574850196246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24134593918960343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.005021609449504805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.165758156586725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4590565041506271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04900571396239828, enabled: true}
  - id: 10082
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
      - {innovation: 0, source: 0, target: 5, weight: -0.792272338171943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37379526600812024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8642530375087798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4766453420188643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8804772924129409, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43915506647755503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8410607848907447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5282016098128761, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6188943498484782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35795427832051646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.165758156586725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2556884976441217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4486525289170933, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5963975725014792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.651608518097266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4249843847190029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2556033181002557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11512044105972226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1212668504811094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5716063917578669, enabled: true}
  - id: 10085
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
      - {innovation: 0, source: 0, target: 5, weight: -1.6942191720140694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22489734712285175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1469713956617555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6737894682139336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7326509331107094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3675325757692124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2643666962226932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6029967409460526, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9361400812010545, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4958762129965346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5963975725014792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0174789540917617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06941665757901505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0901048062318253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8667814624674963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4486525289170933, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0011690266659465376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7253848103284504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7552749964724326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3322038678026746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9725081578858936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6128627825143325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1416494504927939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8301691817575816, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7253848103284504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3118297010970552, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37544259664686375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44411631223295167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6193583907086452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11512044105972226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1416494504927939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8301691817575816, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8242746029656525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7510795123017195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8499595750861806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5819894804393805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.500571901105711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16972860982277194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16456722761954123, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4958762129965346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5963975725014792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.651608518097266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9707538611702393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06941665757901505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28901922201777247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11347388643185286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8667814624674963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4486525289170933, enabled: true}
  - id: 10091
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
      - {innovation: 0, source: 0, target: 5, weight: 0.05556674663209449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.026260884264759754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.594889550862531, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.162278369268843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8755601808529279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6847638503831771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5345128347220964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.819547847339178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4486525289170933, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28847836168768204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1375851549378302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7666824558806784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1679779209746599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2128857619754378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.090182752435534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.25615984498915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6898989474593139, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6660487764072576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3756192088048977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12607747527641813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9730205145924213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35884214412977156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49129526233561394, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5313515770441706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0117814221979367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11764000862743906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0179364117104803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1694943093485775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7522544645939091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8531201480534888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5954899558443205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.076611889625565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5035102074052352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8289606546437105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44411631223295167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4482823691378756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11512044105972226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13467186604453385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.004974854111959304, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5008151237288132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9656856536748712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4249843847190029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06941665757901505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32117051229164134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11512044105972226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0700077102065966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02744388041376067, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5963975725014792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7673492411325551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4249843847190029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4824567121091611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7351563359845745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.341640236362166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8667814624674963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4486525289170933, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7510795123017195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24134593918960343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8736786414174408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.165758156586725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2572479995324741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4001529996604843, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1645603328998284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7510795123017195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15578977618014622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5801572357414746, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16972860982277194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
species:
  - id: 0
    best_fitness: 1.0651963227546797
    last_improved: 87
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10054, 10055, 10057, 10058, 10059, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9978
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.8123966350011969, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.759853535047807, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.3632407874492887, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.07811055361007635, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.130329685673841, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2021663986391955, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.3840820557199025, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8369510712000475, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5015600934725715, enabled: true}
  - id: 19
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10053, 10056, 10060, 10069]
    representative:
      id: 10053
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.16749727030942696, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.199248889786139, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6386674543397843, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1375851549378302, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.4674076172257498, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.08714376018391956, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0901048062318253, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.137646391570878, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.0949799316475666, enabled: true}
champion:
  fitness: 1.0651963227546797
  generation: 87
  genome:
    id: 8765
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
      - {innovation: 0, source: 0, target: 5, weight: -0.792272338171943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37379526600812024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8642530375087798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6737894682139336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43915506647755503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
history:
  - [0, 4.7653047352990874e-15, 4.765304735299087e-17, 4.7414183456072775e-16, 0, 76, 1, 6, 10, 0]
  - [1, 4.7653047352990874e-15, 4.765304735299087e-17, 4.741418345607272e-16, 0, 100, 1, 6, 10, 0]
  - [2, 4.7653047352990874e-15, 4.7653047353006637e-17, 4.741418345607269e-16, 0, 200, 1, 6, 10, 0]
  - [3, 4.7653047352990874e-15, 4.765304735299087e-17, 4.741418345607272e-16, 0, 300, 1, 6, 10, 0]
  - [4, 4.7653047352990874e-15, 4.765304735299087e-17, 4.741418345607272e-16, 0, 400, 1, 6, 10, 0]
  - [5, 4.7653047352990874e-15, 4.765304735299087e-17, 4.741418345607272e-16, 0, 500, 1, 6, 10, 0]
  - [6, 4.7653047352990874e-15, 4.765304735299087e-17, 4.741418345607272e-16, 0, 600, 1, 6, 10, 0]
  - [7, 4.7653047352990874e-15, 4.765304735299087e-17, 4.741418345607272e-16, 0, 700, 1, 6, 10, 0]
  - [8, 4.7653047352990874e-15, 4.765304735299087e-17, 4.741418345607272e-16, 0, 800, 1, 6, 10, 0]
  - [9, 2.79554718335983e-10, 2.7955948364071827e-12, 2.781533848754753e-11, 0, 966, 1, 6, 10.01, 0.01]
  - [10, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1000, 1, 6, 10, 0]
  - [11, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1100, 1, 6, 10, 0]
  - [12, 2.79554718335983e-10, 2.795547185039573e-12, 2.781534327264945e-11, 0, 1200, 2, 6, 10, 0]
  - [13, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1300, 1, 6, 10, 0]
  - [14, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1400, 2, 6, 10, 0]
  - [15, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1500, 1, 6, 10, 0]
  - [16, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1600, 1, 6, 10.01, 0.01]
  - [17, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1700, 2, 6, 10, 0]
  - [18, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1800, 1, 6, 10.01, 0.01]
  - [19, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1900, 1, 6, 10, 0]
  - [20, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 2000, 2, 6, 10, 0]
  - [21, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 2100, 2, 6, 10, 0]
  - [22, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 2200, 3, 6, 10, 0]
  - [23, 2.79554718335983e-10, 2.79554718335983e-12, 2.7815343272818316e-11, 0, 2307, 2, 6, 10, 0]
  - [24, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 2400, 1, 6, 10, 0]
  - [25, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 2500, 2, 6, 10, 0]
  - [26, 2.79554718335983e-10, 2.7955471833602277e-12, 2.781534327281824e-11, 0, 2600, 2, 6, 10, 0]
  - [27, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 2700, 2, 6, 10, 0]
  - [28, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 2800, 3, 6, 10, 0]
  - [29, 2.79554718335983e-10, 2.79554718335983e-12, 2.7815343272818313e-11, 0, 2913, 1, 6, 10, 0]
  - [30, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 3000, 1, 6, 10, 0]
  - [31, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 3100, 1, 6, 10, 0]
  - [32, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 3200, 1, 6, 10, 0]
  - [33, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 3300, 1, 6, 10, 0]
  - [34, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 3400, 1, 6, 10.01, 0.01]
  - [35, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 3500, 1, 6, 10.03, 0.07]
  - [36, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 3600, 1, 6, 10.06, 0.03]
  - [37, 2.79554718335983e-10, 2.7955471833598364e-12, 2.7815343272818313e-11, 0, 3700, 1, 6, 10.24, 0.12]
  - [38, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 3800, 2, 6, 10.34, 0.17]
  - [39, 2.79554718335983e-10, 2.7955747688443936e-12, 2.7815340501726755e-11, 0, 3900, 3, 6, 10.7, 0.35]
  - [40, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 4000, 2, 6, 10.5, 0.25]
  - [41, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 4100, 2, 6, 10.08, 0.04]
  - [42, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 4200, 2, 6, 10, 0]
  - [43, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 4300, 2, 6, 10, 0]
  - [44, 2.79554718335983e-10, 5.59109436671966e-12, 3.913766056703769e-11, 0, 4400, 4, 6, 10, 0]
  - [45, 2.79554718335983e-10, 2.7955948364071827e-12, 2.7815338487547544e-11, 0, 4500, 3, 6, 10, 0]
  - [46, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 4600, 3, 6, 10, 0]
  - [47, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 4700, 2, 6, 10, 0]
  - [48, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 4800, 2, 6, 10, 0]
  - [49, 4.680541802257539e-09, 4.960096520593522e-11, 4.662574056064746e-10, 0, 4917, 2, 6, 10, 0]
  - [50, 4.680541802257539e-09, 4.6805418083156586e-11, 4.65708029203775e-10, 0, 5000, 2, 6, 10, 0]
  - [51, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 5100, 2, 6, 10, 0]
  - [52, 4.680541802257539e-09, 9.361083604515078e-11, 6.552758523160562e-10, 0, 5200, 2, 6, 10, 0]
  - [53, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 5300, 2, 6, 10, 0]
  - [54, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 5400, 2, 6, 10, 0]
  - [55, 4.680541802257539e-09, 4.681033614086454e-11, 4.657075374910432e-10, 0, 5500, 2, 6, 10, 0]
  - [56, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 5600, 2, 6, 10, 0]
  - [57, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 5700, 1, 6, 10, 0]
  - [58, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 5800, 1, 6, 10, 0]
  - [59, 4.680541802257539e-09, 4.680541806518579e-11, 4.657080292055809e-10, 0, 5900, 1, 6, 10, 0]
  - [60, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6000, 1, 6, 10, 0]
  - [61, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6100, 1, 6, 10, 0]
  - [62, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6200, 2, 6, 10, 0]
  - [63, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6300, 1, 6, 10, 0]
  - [64, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6400, 1, 6, 10, 0]
  - [65, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6500, 1, 6, 10, 0]
  - [66, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6600, 1, 6, 10, 0]
  - [67, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6700, 1, 6, 10, 0]
  - [68, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6800, 1, 6, 10, 0]
  - [69, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6900, 1, 6, 10, 0]
  - [70, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 7000, 1, 6, 10, 0]
  - [71, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 7100, 1, 6, 10, 0]
  - [72, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 7200, 2, 6, 10, 0]
  - [73, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 7300, 2, 6, 10, 0]
  - [74, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 7400, 2, 6, 10, 0]
  - [75, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 7500, 3, 6, 10.01, 0.01]
  - [76, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 7600, 1, 6, 10.06, 0.07]
  - [77, 3.066389824472882e-08, 3.534444004698636e-10, 3.081703802612147e-09, 0, 7717, 2, 6, 10.03, 0.04]
  - [78, 3.066389824472882e-08, 3.066389824472882e-10, 3.051019352622105e-09, 0, 7800, 1, 6, 10, 0]
  - [79, 3.066389824472882e-08, 3.066389824472882e-10, 3.051019352622105e-09, 0, 7900, 1, 6, 10.01, 0.01]
  - [80, 3.066389824472882e-08, 6.132779648945764e-10, 4.292945754262028e-09, 0, 8000, 1, 6, 10, 0]
  - [81, 3.066389824472882e-08, 3.066389824472882e-10, 3.051019352622105e-09, 0, 8100, 2, 6, 10, 0]
  - [82, 3.066389824472882e-08, 3.066389824472882e-10, 3.051019352622105e-09, 0, 8200, 1, 6, 10, 0]
  - [83, 3.066389824472882e-08, 3.066389824472882e-10, 3.051019352622105e-09, 0, 8300, 1, 6, 10, 0]
  - [84, 3.066389824472882e-08, 3.066389824472882e-10, 3.051019352622105e-09, 0, 8400, 1, 6, 10.01, 0.01]
  - [85, 3.066389824472882e-08, 3.066389824472882e-10, 3.051019352622105e-09, 0, 8500, 1, 6, 10, 0]
  - [86, 3.066389824472882e-08, 3.066389824472882e-10, 3.051019352622105e-09, 0, 8600, 1, 6, 10, 0]
  - [87, 1.0651963227546797, 0.010657422656104759, 0.10598516114358315, 0, 8765, 1, 6, 10, 0]
  - [88, 1.0651963227546797, 0.010656126172786894, 0.10598528561949765, 0, 8800, 1, 6, 10, 0]
  - [89, 1.0651963227546797, 0.01065196322754681, 0.10598569591930793, 0, 8900, 1, 6, 10, 0]
  - [90, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9000, 1, 6, 10, 0]
  - [91, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9100, 1, 6, 10.01, 0.01]
  - [92, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9200, 1, 6, 10, 0]
  - [93, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9300, 1, 6, 10, 0]
  - [94, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9400, 1, 6, 10, 0]
  - [95, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9500, 1, 6, 10, 0]
  - [96, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9600, 1, 6, 10, 0]
  - [97, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9700, 1, 6, 10, 0]
  - [98, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9800, 1, 6, 10, 0]
  - [99, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9900, 1, 6, 10, 0]
# checksum fnv1a64 e1888a0d14aef4d9
