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
  selection: random_search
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

rng: 4553800442733507147 10082309183244379115 14936099697195116387 4281863095405060579 10308533654891756909 2227048439523401271 6124843259475531971 6102207406837576246 9038423565369486787 2458627947592796183 1238330299963714005 16105489207650053871 15910752185305366317 1518987351808842755 3133048109595885774 3598639670707733256 2475341711420161185 15761667284453681499 7710712611535591106 11695015824493962477 4429741152287120680 6186144156516325963 13466994289208395192 3192179564594845535 7197220621362388204 8067370732158244371 11979635671021551250 18254148868046531405 11989932069235072975 8233924305612218990 14251375496171224430 16643155857007056934 13133612565285437585 13174239625538174200 17205630755957333457 14891833119229110187 13752663915133683693 10145453753985247354 5096046758788673261 5987300980822573337 1687553026012247282 7557449977566536122 2627301226670274752 17817783990691999195 2226259598675480690 13433469211764552604 11787331772492372939 10848032777795552602 13600728251332978156 6147031317788822447 17643373925917055767 9973410346686156629 9752885690544226558 2549614686689827544 14081707644948158543 27581130601856632 17336099575852732229 18245014958799143923 2834527951524075656 14636195429533689351 17672920972510195039 14232210056637036862 10652903303093266813 7604621997588257198 2145907481632224216 4009711719600934059 4747354335572077245 2686502921705123033 4384719465085284409 10295746137746702948 2599872219634466405 15734851720314654391 9426413819476693749 11444920523256084854 17297784737546765158 6444420574235947345 15433783246321678660 3618870920140231660 3876896241840977238 14504421824383329528 1953224638563293280 9496277058567816341 11059158775737632057 13524227242633449225 11051081678549204893 11483677545809775402 5631906303016191793 4309052726069574522 12711356239495864851 10290218523026489957 17326817777398702354 5365851990198577730 17613132877057763910 7543034343893053635 9831684994462618266 10074774053308032047 223354204522709668 5150692618562576066 11897791058323390684 1845779054366667642 9251200761239497052 3052539362215350974 5926894198069089060 11760912420946901630 12736607862981685439 2482223864457453606 12733825647375053249 6858840706322871670 8001755176171364072 4145153895023127087 14684995622466658073 13174883891281903664 1780321807604047722 5596872933297593502 759511526225453153 15910319097422535844 17286261745866746731 2372974712562657959 14317420179747366109 17916451469699997442 6181454592861680462 8165279716389567513 11922135339145031702 15538578124444562731 4639436358834106089 11887320631409147817 3498933528969644304 3554760776359975354 17544514858689750220 2819009494251114466 1737104189144118977 3999572645411488270 3262249287559268045 2834185119224045072 114681977821399116 5183797659700244404 12146033820730217772 16254576401822962768 5125568720383494736 17948727835073320823 1831153720089146351 9161804931863112341 12170603411258661404 9670846353701584260 10955550707008017100 6471991016649198655 14874256789237767066 2413592545727315213 9773563318863657530 4967701829169276024 6418058654244116737 4904310286165327951 16853916993965028328 14130859763191817303 8964919357090945683 2642256886301707224 7946337464102603475 4095466881167790387 16917135576954264583 12389869084234584425 13420932234587939058 14572253868397084029 10414803563690139573 15892019596373597737 2577715864363928494 15100568378401209818 14507551400030868548 13487844240230633670 16329913639855267202 17245826096226731860 18379006177189201155 13510543437714018882 8931922260076275402 12029435896999624923 7208819847537060129 9072401136968130214 10791885959126874936 12104605397901953389 22517498743629279 16438612142397449115 8690043333068928889 11165395112085983441 7719426498068959545 13079422244217362423 12661949748822776371 10874739970156562049 11194613243332608996 960923641181067875 8228823250632825953 15429839754638008640 3573507332417688751 1005290461596503619 2182358059830396761 5402609205422942290 12475303385127852275 5551215116888887267 7186862536599692693 15884936691195523899 12172887585620750262 4203117830189857358 18031972025308671499 7327753081806107417 15108779913298311416 12919288568915040069 9635340315762132691 945387248274803598 7937162251765930394 12751015520969610554 7065139694855652158 7751926201650624399 9795010485235470119 3299653483983826373 17765179141445094671 3487527181175304251 10269539021297002622 5965482599048589499 8163766896973118126 11294639489937328635 17547360254331175443 4506449206588335670 15573847220114423135 11706621089228835213 13412953957098539946 9794071473049956842 14287065943349924260 14086926718581573626 10710674121605998504 5443648093551358193 1830418619065989218 2471347816405389853 150963478139400943 7148187939280383920 4441181936374115240 9153620875452207098 18355323637098596144 16304341838781207393 4409792375515566780 4149893100280092451 3058242940019436350 3590915340048575960 14063460250038232854 17509798738752351156 17781767503617205401 11886311165585615861 4719331977957951686 18426860190638363365 12456809177199538632 523363159960181097 7277793942121217854 18035350763086657836 10914996519942628405 4850868698898255120 10618868423703136493 1581334918605513488 11864928874273854368 11271142456802826341 12056399008315838661 1637358438145924474 1747260154488044085 12049610824307329606 13752280357194865232 2344939364047263412 9665280828412322424 7413217303793454016 4610332369623143135 4332340564040760998 14692662201278969859 1363744832354988714 17361921295842436303 12143236228134607691 14632216789571130354 6479880152814567725 9070693498445104621 11938802528179979569 8768351299186133679 7161432598842757003 11380094358098159122 12783475972985392217 13296936323348778900 197418937620980972 10236632836631193005 5429514497069226807 4514712920733256301 15082969426661021186 8934950706544954507 6116212864685751816 8388696829689177292 13965055492215935318 8825468301077261474 9648651121053423216 9643784030358255409 7194434300307878826 12247741734814960342 3459056683134636942 1097308447897972545 10375335242143642224 13728467821100679260 15250004880928767533 12696067060697623431 5099026010679862941 8301857767561150302 5798189957363139181 3860092262344168054 15678165074044429180 9309486532629338393 2757242971964641001 8019481282302900342 12823310086245540139 16500220981349860180 8221535295798701174 6121305329132362558 10388704205738281748 236
next_genome_id: 10100
next_species_id: 83
threshold: 6
innovations:
  next_node: 9
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19]]
  splits: []
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26787116396003774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15870884990601786, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8189656849333506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03568045308362877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2902363925128022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.751114386423424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4344530137339857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1019947623559696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8379976371646745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8481814100427199, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6914663657769042, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23091488443408137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7763060946495135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5411931263543766, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24750025086154648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5179468437907251, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20648372254493763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5699275496293033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1504189991541074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6016695208252076, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7678017423356776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3501835295669866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46801890325854334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8613039464140924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4511258643000826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5868835873900395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5868125346107027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9696291628312199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6267250775489481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38841944269704354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17008388590032086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23398153479007844, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6226794594744824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9153845558755487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07392939411585542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3829313012742188, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.44272691047000245, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7861192746154897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01944228254837599, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05987264074079701, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7985866205933261, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8666373768929441, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8687580531794588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.627474533341849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1344181100351467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6732237532125696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07786645971672312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6949058702705275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.644245113461815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5017712781139381, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31202174434950125, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05899164975416782, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7307867511807764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5986291786212399, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6820451766325732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6930600652052274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.811653123988828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10117249477443724, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42238596148980845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4115253113066546, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.603433966767873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6075817887412929, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36742849376609277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47555341422053954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8223581767427193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0943343841159423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4412392340121438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5814182406648292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9433296683091419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1295843510724044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5862897061400649, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2361102161829609, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37267161954928474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7393936029248591, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14226863428391634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5046317378249892, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9166512492222789, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22060246533100658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7962049458808951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.016178761236290695, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6355967752258429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7254604608400776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5295674268395036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8610372701160758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45850292883851496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1383487703952908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07620691581126837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.044973406873809685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6051697193429917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6287497506475894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11099615047541378, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9214108497461133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1626141188344854, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4301785000747709, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.050213356994462055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11197073803269175, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48626833086997534, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5186697330598191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8599832387387791, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8743439615092521, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03159885282287456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5153116212954918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5300372853709958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9673488135346324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3669206950971473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18643959896338935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2707812268147296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.030444070149498348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1775115477488678, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15275230445901844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5963991540244271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08389739817481034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5307585095562581, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9665289176927141, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7559839203731487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05936640345629285, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2019118894976959, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.371202304529696e-05, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9321240692381869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8225990477590996, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6395113336499265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44164035431569393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40530716842681236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7546375928644793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7390541253820064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7670914980799091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9775084250594017, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6264205177387445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33612207946196304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9914452057997309, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.38302531603069356, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06779001890613978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3101442740547067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.674824418570938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5513898000109192, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5233917641621029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40437280157262356, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6780254744670222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.36986021008724257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7659429021928645, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4791288762039221, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12846005329787746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23243420764908418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7616530871904892, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.32519388699979057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23221595076337476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2956124292936062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9064193309372099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6338096003595528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7641031201366864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20668795074809587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39961011397721413, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0991070497067803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4609920650426669, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8118505115110857, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11955467178178258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8126599335982221, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5160325178874361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9930461508360888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8244414504091662, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5350238431770007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7086877479122675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3784462212901363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8346932979730919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4464575203308401, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7628379845310691, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.942369573687339, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5753905274013875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02591170046247182, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1874144210769193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9455879113347316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09001051054363218, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6155108755252516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8416529392376506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5037209032185896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8829578595080902, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7222412663520696, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8731444688985881, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8029512480930026, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5636137025247021, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6743982705457485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28969415303196056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18799561215534144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0724856063104391, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7943835424790555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2250074686122323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7229829318865575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7845960579256193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3318373734639475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28934609538258727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5616301616753223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.014207938400230491, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5787474898141116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7466623315829017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6486745225027277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14977370895472997, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6678871746776596, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06568930760545766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8357985426533325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.986957866182449, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07456817228791257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04230968177668459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47746388232506276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7433950368224354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11936133378133529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09563891161118443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4352076477338427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18355149241537272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6102193668286142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9109132590862763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40989298226424187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7944676286377668, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9893187973850219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6082646488167669, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4791797734988945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6181806788591229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6535098487038542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18311550765286322, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25660840164040666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18656941499344115, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31894892536901964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01353572283682758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10949581983446555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23987615246128846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4874340997282711, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20261531690876167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2735268166878779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3200568822456398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5408949496334743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8873322941982484, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5844023414627035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.024332922921812994, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23268499089931827, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8967871285647604, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6911013064569103, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3885066623965192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9045647387341362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1968617919051172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7034705084647097, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6021589731331443, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2579458037100506, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2034887980593829, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1861488180353683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7623894409609218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3110766091444852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28159971885802104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9694916583849658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7709250070116704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9827518927383543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7917608663087778, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9093037388109377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6547772811213015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6876336216642736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03306879540713492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.01471977458583651, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5818394671907978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3048537200721366, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10682987006659461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6706978718082739, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17839397177419958, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3553014995891264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9004962706431441, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.00140377644100953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.39401321285703705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5051798479951874, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3594838818975654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38586081331130107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9252461485944896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18513042541920677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4949123515334437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4159665490564992, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35830065380706344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8947222720871284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9534905337810837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6052875476770421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17489387860776384, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5247362122145702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.049206126219679236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9359149965989113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0764219890228357, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2541731326189949, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9200087390757796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4682155982669216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6312384629650314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20839534351428157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04591102523019952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5391225604538845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8346146853612704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4422999979600264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.30806166805358615, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40961800711189467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39508993548887417, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.894702969244396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18839454818247625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27944201862177986, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7605599209136562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18020275591841672, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0064603058512604505, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24102071308659911, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5752216083750898, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6275469498206989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25228555856796775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1285794097255022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24472218144074898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6972368590815194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9813600662833133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4693050378785262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5034470975974226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8407887827253526, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41412712981147193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6344636443517526, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09620365037076062, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23527110537164053, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7576911781510629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09484227670048484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.13326051879344458, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1762008440928049, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2738034039614552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5695320228803649, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.28340192836129496, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23757294717667854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16047670015875792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1450552290779259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7611526904310506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9874690131924102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5417332283343324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13646142074611345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9669289465763031, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6950541072741785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2877283688528349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9008769019142775, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6782105785639707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16257290869181684, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9856749066159083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8592655835490699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.35654105941612113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7392669805799399, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9112424833233961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19653523133010475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3155353402569616, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9717002380090409, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9765865754720136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06370751282669174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.033226677436273944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7052970205913016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3357722160294794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2229018604140689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7145562989576448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14874699456898877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9985412124549224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3204023907298206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24835485086883713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15257262137806782, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25900084739141405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45264971924261155, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9548326558614482, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3423283877174861, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18922974386194213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3318149623264792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7910364434066428, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7754485892723673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3380734801409959, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20160859002181897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29108493625660237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4579967111334946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3927245006381437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03990033473079557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7510075572865995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9748234307179238, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1853278188680254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1457163665555825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4968880946493699, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7335217706425605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29541870171965656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8713819077273708, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32951955518948717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5644502696421012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4042030296159398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3319552222134077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8406959026274008, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7328276526015569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.055630248028998075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2629584267941072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8426070641764176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8417164389047782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22884390553539724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.026076405958711746, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6695192991724619, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1895484927797173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3132297780747426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18701733646559138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6275768165601228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7545322919207944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7622403450566106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9605308974770479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8330132322990276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4622209249709659, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7831514656216307, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17905674318149445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25159749513060814, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21749066183795662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8714914842581454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.773541514955211, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7438096684102427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4133186166248297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.852058309718676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8400334956686566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5873526542686811, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.320420917034528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5919190731873878, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8636681811078681, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8200785466467335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9076974628977876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9944561474532112, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24180165293480194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7504553474084714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37958033586728046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19989271260297525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18076732768387038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06937754284016129, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5570962022317507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.85452592765348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47723770048922054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19926841693716302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40981805653686765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8544215342556045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2110245342956505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.773972094065567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30204393117738815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8951574352635723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03348208598578073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9609160815177888, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843676363645754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3665919002447582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9010749999477672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06281576092484542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4299635013895462, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20072197199389596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3200714688612736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6457484491098349, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.01931726992418681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2772523825564377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7518862178500436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6806938421116704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2795521265479741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37979043707482996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47661767293140933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.006422256146383809, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6746446809868409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8412878939522943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23727495316624658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11796100098529916, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.39031504211439083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9354390730275324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5322095665788507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9745914305844172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03635691284744613, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.334346907423305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24305463186448506, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18340854393409223, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4379530609194888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3777695896677684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47694743605427714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2191898759475004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06933684466566481, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.029261560261431452, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9929238522304349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13011725356763248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.006635840007714222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30718974581565917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.005552073172099492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.021127117154197128, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.36517462158673863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4166949105428255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9038055489069774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.63015990448884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34842429711902256, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19812771796422068, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14814842104072357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15475095713816045, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6222394914080629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7414531146589871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.57565773140745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.897358565863575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6018954510940253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03230535391650946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2490288148875317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9952226455808117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07822312164626966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7607632754178837, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9468809280033257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9629300484008514, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9652877813686693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.393914371728985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09423448244304189, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5394318148907351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5295492842705334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6152269179399601, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13139789735625262, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.85103240472579, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05650396625139775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8338320498508651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3551253935154799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6188981736442623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6331355248634287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36828007699497034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2558306864126545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8972778247805868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.833417383032607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4110823456349324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8769457207285101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6313966385813718, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31467917897651754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7897750714584011, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8065297026862777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7802631436282896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9270665201617916, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2177284017859078, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17123113693537229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.028522037727984006, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4949266471118434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36769314681664733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24720668412351987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8590151958089784, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1693850475973282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6652485677188478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4625960365782007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.009325107762828244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24246632064224083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6702461331310454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0973430868095666, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5195691453016638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9373539913254585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.019870918337502985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.015689875276252874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7192381485927224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.696936695405824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5271389455508491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5019268541642428, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.018972665044838966, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8075071352613137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9705284309843323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7111834782528217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6985104109129929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6630017249967091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33779097951944825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6253725773311747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.346679916429248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26490281550462846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06519749175372436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7044490036160551, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33706232964884486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5281535840384837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8529290972804784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11841801189230239, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03492972854758736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5647111463646994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4315960631467779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9570987310469414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3433772073384438, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5219526655646853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.249401331627072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45284912444448966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7228769458180109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3504079743034707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7912953979148103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8947703314664395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.746356015122349, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7971772570628617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6047475644990639, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.575729807269882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32933577233544287, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6455866252693674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2570969353548187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07840251730917869, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39151135126449144, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7529681914233479, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7076993058085941, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18846815917913373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3685746803325125, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0012974955759914586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5517357925046675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.923791014797994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.170491738950026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.003433337929092284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15295730969654842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10069995764050166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6393202616504698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9503902951756933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21015359124153266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5310706781323633, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47377047626093804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17354643490895594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3690326622888651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06938973580792851, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6490709037869942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41637809244790613, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8913620829548428, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44749533184051304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9135652659220292, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2427965118117481, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42837472171311264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7715099322173558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2575820286037753, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9493160565246279, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.014419947748970152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6978169268520338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5020920560422466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6693528264703323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.781043449259694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8902152926337834, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8175891303522687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7853431921342935, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6632967995593133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07739787495540473, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7057151350568074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8801242275877024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5951591241950458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8080660673704358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1318027231809782, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7989591291926175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5765197153447972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6261145696511852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7784582762542862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3528553281825353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7303032449907854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03378238217442253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6333982652223384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10468286661924009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3600921881761343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1799717863796373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7542677115350649, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7384104392269015, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2537408018491374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13144914853263323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7758329150240579, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9457244330066743, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9777311986544621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40239713429651935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8322463344004059, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3409396246184866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8682920163901884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.493913166922604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9354865638265535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.678969930360932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4052144932847612, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8793200614805252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.062116018605645085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.537331187804954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7510399289385565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8439879301059654, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.44781203455144314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12803267753655412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7845617646880065, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9549063694232167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.564823708917471, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6598649843933349, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5815476565917217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5696753212723185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9480335857777213, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7966466623839468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8472704840829786, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39229473156728956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8808021156140957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4979012592607537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5099166379449271, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2348115164175213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9046399312319793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4998666658423492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.756708444680465, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7154579282543583, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.726004967162988, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.793743086217146, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15358794874503756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.519567625526961, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6158616560299237, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3145621912410448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08951513703671421, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8988856309276865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9653343125594884, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5920139800901174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6419011777625845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2683621795093518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5448157853257896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5519880751159054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02691142499178989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.223557855687484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5705539665128472, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30486590919190437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7414252373406685, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18862885564770426, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5571254901050604, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3976086855940637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4666129995169841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9371025246292806, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9466196502803423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15341047046251122, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6155314046754747, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9666253259626088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.963976098011021, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4623003595152142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6442653860999299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5944259755104027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7765268903730365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4331210039874489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15686870114326035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6060320710538933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4607776021425396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25410553195063246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9884813795271365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8109571271621201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6727485325705971, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16990502256185525, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.27232559250862276, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.35942469506067876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.241484691138091, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09494454385231021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9791109844921513, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6560716008312384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.829253772086121, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.955196358834236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9698688409560381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5984985352339598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23281204077208195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9838755890597859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4330319730569774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38591575571411263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3513259569945659, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25746249480878713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8596420722835694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.393744389652545, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.826724596017802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2371722756461201, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44296583712040216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7721377791100079, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7250739047331469, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1492312668139273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8330978485868845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1887861440494889, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9610933437464064, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7341676167196305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6517348754972383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4150851312315831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38372731530489146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8912037840941569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9909681425820818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5581299010563021, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26884874710987816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2624959523700632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5063775458211797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23430527426709458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27510746908997286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.613976201330847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.31864066289134385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1412709838079782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22195136003490012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6582538317669966, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.04424497984903919, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7908006754405152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1742810166002695, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10269467228313056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7584243908003174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8566538075395116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0023204386340294203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9050538894441615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.765691043829229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33336949546228456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21294439458543124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8995969962083898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5008036503039228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.889166924309762, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5055805226468326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3177386216833873, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2842822547331658, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2048011107061134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2512352580197492, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9276759936287087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21062788210768368, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21530268878011305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8640663993227362, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.047327633569700156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4304364324113241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10215149457100292, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3576148154850096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2934423492867835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8013824218394117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5886282998558814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3910690571434363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16400850965830083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9467681235187266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5742941758149449, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.307899430808775, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6751674632723943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9320105773478964, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6025168149533564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0959622586356268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5217784042695046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7690204482542395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7252332354799904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.019248304886875678, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8765675767332395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5857084284207272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15557912357882486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.924918987332612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4882537742399937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7854728049021182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34425263394522987, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17673326605085382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5987381456038727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9457241057139887, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9907033699837791, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.77070789945558, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6629255284371074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4815239212302984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9247366556096592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6426827789670937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17762463719141453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4906074917500485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6113756163661987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5224266593123044, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39884797470679945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9358814452601834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6664756568271959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.735212612467788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07469339337160563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6899683113284569, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3641340123827732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47955401477257786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7057314260687573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.26572586729367687, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10478984558927351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8369506390884327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22915492182737807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.805714494482628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.655432663280928, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5057255925624715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03772610101533913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22550212035780248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5098349613802913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.029043597000949273, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.998099375488293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.008557343599093992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5436275085881612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4422899994380678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17779333106334616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.870199701278066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6983396929827401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8709526864902477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6797295082733323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6360169144968726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6274309469547268, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9187006342306299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.35373863330455735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39010325456052475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2489757422756922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6372133513266309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7077877136801485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15382398081869453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9793430012992272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14020805506366973, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22379383383453977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9535253116462168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36957324882611164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6017584141132852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37746271959684385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44666313027939863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5665832009788558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3637747892418357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4103745571479134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0826969683651031, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3850761807594145, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1608956764681322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7164281276384667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9414201954470172, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8480588919579339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8958534135980307, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5647349072366392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21642668378614816, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2756010065546928, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8002234700468516, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4021223198928279, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6845606690563779, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24376845032787786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0516178537766121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.571167171665999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37147698358504466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45738281288892857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7380078771763887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20704342398247433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05216987084938873, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3310183327338545, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4717426737030008, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6929141122685394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43264556887901695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3945994321912205, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.018616137157559054, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0743865887301669, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.023453030944303066, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005272405373112132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4496190812594343, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5087618599087014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05042450320769443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7794098925843445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9852201502279538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7326132339138478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20183173477565486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5865348949345011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.002695875986953533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.998871739034491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6463052600939991, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5180625317236263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5495268603589525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13923284883737264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4591976229556458, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8989193020186654, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2631287221205787, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7369076206055993, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7394703864232359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30362284178135646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1784807586542907, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614158874858348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28128233955502924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05560284988181219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8616673524086917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24825528294525379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7563134407121954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.034589726727499936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7984413809713964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3096603583033375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6072563198823526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.586393203788643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06755550542693367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43460979168265723, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5253951038883462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8201138342389618, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24681152607981138, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6959385597589347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1612188140265034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07467821026780208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.961347272523009, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9224199252783727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07296763363327319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4649857678598195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7583448542178919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8977086114627855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44917299635928076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.033735116441883095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4160452767820728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4865130719300659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5152872651430638, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34770091307580375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5825156866023133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7899876950667439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36303241661624863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3186979147961464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32074786846402636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18554382479138476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39495097120101863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.49312444387607735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.396139009158744, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09061086867639401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4544167330767199, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21520807943554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.105452184390874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2991098628200668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09782411044347561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6880291007840484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04461618235590392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14401891314789217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.533477974103193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7284470147087105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43315462797030424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42072044654098906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7115175710371175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.02581584412162008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.059319121268946784, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.37484240626670684, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08677951322952215, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7094852565493577, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7942247338958972, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2715604740770765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15075074625454898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0941609840297628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9871100064575913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7868829770856622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6479168437710519, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5655823349475988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9390437676103502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7325260677627021, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2983064993640603, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6322599225099084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7175300723753173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8374689429480131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.012544039262795348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9606340298435032, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20310768931383016, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6098590126855139, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8345591629179654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5549198132861262, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32287647501090433, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7168002188161242, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7005443534203144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7182294813405112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48755942544785635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1952791757852137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19404917444845515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48390760735385663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24447485970677718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.567945315005242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7102707643156185, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7969229582135049, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5123310003741031, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23405452163555474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.59168614052785, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3005099948735963, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6092106209622155, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08128585702329971, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11909516114068897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.99747526298068, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4560003517114377, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5122689705696637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8742065506849312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8305619603947123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7890099226153198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6775643172925516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12987461601673211, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9809830449827315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20944078448254566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8296552605937031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28367956520844717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13803324076320744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9336543490886042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0637115343178245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11293950558987365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.009633014227376169, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3375281098435785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7470278214890473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.043976478233938465, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6684747460710314, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7055406897870347, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8330650185529607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3264886841349923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1824940772931234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24473893719025086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7058622204190395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7589678362397441, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5926178563643658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7217935201493384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4986206106616915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4039330739103919, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.508598037077959, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3477723302056057, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.29795090668124846, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2942985354147143, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7180545829934917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8665813724312219, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.007146033705648369, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6699453788760921, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15433598016117922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13345781071920038, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47166511925579724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5365197214565773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5893877735224189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7177627611005339, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5795989590879125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9780486488748543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06025907737364933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1606138293098638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34711779270908627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1347921522966402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9979319565036404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10901604073834492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.972553779562801, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11264999762222216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5297582291440648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6934884874589631, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5969491156037181, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.048135925310545113, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6475088346120046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.046175192439889656, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3161875409897761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6835797349445738, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7849331853736559, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6265362366497733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7112957390844867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09512148332250026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9132964420501666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7957434367388854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.981318956157881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1008313775332621, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.013224527336007208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8079507749127188, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.55494114149931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8505464376463265, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3356722981279374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5712493783529891, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3588293610850566, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15607792120903197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6325246459601193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6080410443314936, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9793210083664576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7504839128765879, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1769432631279122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2604267270098044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9092087331378773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7607560313065114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6717975566309435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4636438193287655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8705150222950102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8488565199206739, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21707388184808774, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.35083833003372833, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06803969376795549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8675216844318867, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1326546399788302, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06587119188412016, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.46637084994642364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19072540609446564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7225769879123518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4731732622413092, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2016732984466345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.00921801295463287, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5945515839113207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4562566649241999, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33939715958869776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9315718757336959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1332111536681102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20219614791016705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09455124867797071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2529102666469538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8425406353912115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8846809852331468, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3415400004016418, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6078692955526819, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9842689681265311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7008920165039485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08825341754643912, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3546391795374304, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1284591187979358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9971161331409435, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4599142518413275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.882370501100264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3681255999478015, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30513189891499115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4149830882850818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1692703672310023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9096150150398923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7258114749555613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6934922094984759, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0775061295627919, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4514562693518853, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.004832738553057325, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4312857449087022, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6041397412231093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10476428268196614, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9814496393774257, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.001095781958880826, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9155112957196814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3398518493359921, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41632572611313234, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10489564527189099, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6084214235077556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6432568105392202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6955033962655242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1983312310421914, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.396360825693044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8610234944395585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6070846111700596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9082205040171802, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06719715947674754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6292341634748222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7614193153529791, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8739484841071148, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9330850139329783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.042986116497175875, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5807780956888735, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.43842338381770185, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22562206732635404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7448441059500224, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9948481022611846, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7462738902604609, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32353101738914236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7692257805882501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8577001585106447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21551735225110535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39620862870967977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05268694818351927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8794854354673094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7641025987191292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.01163535427686746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6342800966410909, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09845050724193616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4162065473204961, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8098860843874951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9403873154490474, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38180947842371293, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5545579376192611, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5614407695444703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23418323867731727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.579489502613634, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565879535091578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06853447038604621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2949810863466953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5918975799542272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10627775852359855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17750019994700228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8569158075574006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26242142258282986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41140362499774885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4099480199119323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7289092358995215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7292210976659403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6349711033610872, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8589381934549001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6414722400478674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.014274853038138247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9450460212112779, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7685084814223828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21219855594939663, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6979210359546122, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9135567853053774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6389092196450299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11858433202170637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2174002909216084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6035306260927673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8296541601691065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.053771148058640694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.620524924207067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.972315186049536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2509684336168496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48506286865370507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8739955090089631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34404341464611266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03141972956811423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3092621951449419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16280526902339032, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7707713974590213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7715245216376783, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11487901701227443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42678473916526105, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4882236489236431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2817836520618955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9122549632427737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3558538770506483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2518171621709602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32895769102347794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29108422102623965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.715730780632428, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9671996518774413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4353355268903172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5039795498332287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3276202522295464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28942391750644036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8304531571837501, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.47438602132887664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1336641355043815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.047527197076147276, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.664319650969428, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9709981146271112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5484576647839972, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5862616080018339, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8358745028407424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3512984997457651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3711597518938268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23188201529324415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7017889744366808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11730967771077361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5510479271452915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1874744977518057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4860339106167879, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21039632896194194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5877601393597862, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21528487392539564, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.09125771322726939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06559314913672387, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30265216548147156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7864693852085705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09763252367896458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07594886064486062, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7776865772231687, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6680767446332394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7066364209225295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07199672719780503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9003157334396286, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.677394433084892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5075093917616968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1369919378568003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4245545707785956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7659733393664994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21291375843195204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.614850218557051, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5379961402083084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17964046110126008, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08463223054175728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5833249746836273, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6309299024793285, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17005895880756627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9788397001734188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3340584889713032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.33467624054558365, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29757717783023296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4751493107524667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06422210525828675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46418365294603436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9952407634483322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6679165884029852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4179870662265526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47495019845322295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9841403233223487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6728129927701296, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48751715951426267, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8435000982067227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.30997969000731995, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5278606346264383, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05454484708620355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2600517439899743, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6809386078018205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.007285727322541069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16865437823923957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.518942260986546, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05101319412207905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19945923322965187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3337693176198604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21577965572797075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19345744140276966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8922391729075994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42580043556406344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.011718336872573287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6458646575539382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13993783130301463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4035243749552011, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33863866012336397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.800710213772772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43439844010677753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7687257578198345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9569565661360748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08437085216449347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09782889866858269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9173805797173484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20260744218170768, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4520767045036711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49811968734504886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13612587274389942, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23761212464148862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5552182754974302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.665256196380712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3692033886279191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9807553381612397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09357995262804741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28894195606090123, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41862827927465585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06084585081050897, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5029594973517204, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4657618364735059, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6872106529418394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9717812932607923, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7827464090291796, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23819594143307432, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2601460040341359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.31798328276646215, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9741005929183628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7830374973233012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5360718159807056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43936234859609047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7206872975371383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6409174676094613, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6641519478664952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7052824307659564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2987299602620237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11423079624011567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9104844392240483, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8610118843510637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43863872805111637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2584790857204924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08366099799501558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6040602337230483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6784092660187193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.835695610166975, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24002544336819098, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.923745292107766, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30133048049099354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3109825021852919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37909860852396116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3757901200913145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06894450356575277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8487208302263225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7918313687261114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3356489964727938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08158196833154174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05841692167993684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06591191578890543, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4498648830449059, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2737986103458685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6034450089548427, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.616522178397525, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3887356739251713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4421262609484251, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3936875203113903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02434694691087924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3522679680984395, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9316929636196167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37987441915222275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08111959023771687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.76221960837158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.437083856898262, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5544091613670439, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09083769996501023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2522501865969944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2681571982514397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5271554324435297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6268038684827955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12568582680433504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5401272583124401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6832249878464975, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19588859797989433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4457196898193341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6522661134134768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7230857183232136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005741376038344015, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.841154048589746, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15634650587522136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7584666260675283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9999996604106256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05843997119873112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40049201909758003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8958452338480531, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6001588869107972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.662434488715911, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7201371009447266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09008268681617304, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4752882373098233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8387428287923837, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3731318986353209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7564845706228829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.01866260997194713, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5496148856731249, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5149457929082033, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.884538035936757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14096289545133023, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3895694499966682, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6240832666571483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7990926205582398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5966200174990506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6777846925464521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9504967007229292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46678925699201423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2174618945699449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22167783966573884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8044969195300824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7063033715975953, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15557346223536106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16314416216619465, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5324086242339341, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7823166263207653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9753833376357719, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27181358656570254, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7891230875010717, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.136347996618716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07740660274881805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21884649517486743, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8114814466684286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9030245921604314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9664948149216477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14014742519922962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14795403156109854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05363486211063262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05835767638671485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6133086246601915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9493859461440239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7034350016166637, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8791731552881743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7358943901375745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.009564883019138382, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6379429759051458, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.29026326484023723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367797606409187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6177359098802486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6123705192559452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8529320740673385, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7836472737976208, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8619914711631977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0839995803427227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.473717619331643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9700372079243986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6288076917713412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05798428584997195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5726135946653597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23095776183144623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8655625560092925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7256814540935841, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1713980806859865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9342564456393083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9467790904553137, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.566549399965601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7876916588295222, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11362644937348376, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.40805688484548464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1704943624265456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3042906927359128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.027053720569678363, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9901480360540629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0312763503855884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6918079206374959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3681436986718978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7687619675444608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4330936868811637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9666104616822846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8944732976169185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6571947100910911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2062245697382843, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5294696241306502, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2722245873650555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9914568140390616, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15935931004280368, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3767799540496837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26812873935790926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07899307447718651, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3594764787237432, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0027956413905383393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8319534562813853, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.010579225539380177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6595154711270026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17945790829392205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2110367744467727, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5669767163189139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5689606847566215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9162932543220277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4359014082226558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5527226179524434, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15203959195089745, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03738294407910203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8236568007136684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4798012412442114, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6917366746392826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2672710065950279, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2676559030402885, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07570756284876845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03371296846994265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3150111651908718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10201616919745837, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7760917206071483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4229943255858233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40555644787996603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2020354383439702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7356479670016602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0902381069569742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41216516627803634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5027784424048163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6347349873863855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8439284183056595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7599481635222873, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499070769579381, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.029372453020344746, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6836067420410992, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19942451229805114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12019944366831892, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7465299357043658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6219482913363221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16093562087019042, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16350265008906306, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1788989127194549, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9537980839464835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13608829586876148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23023323006312668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.823040200309259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7750262273679382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11503617413983092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7912252141001488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20079453527500313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23578455665302078, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7710185925598294, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6873035762762321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8496058637210777, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10822916895114476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7572527584880664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25761702769421313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6851410312469322, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.80822430632368, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.170055518619475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8346830048674889, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29423111845306793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22327068879771006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5818084902936178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5147015981306962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13864385988005945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5586467176470862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.916491123994045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26609091207735025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6393999388206233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4507103746713812, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9971194696835284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2577557490733866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24822119870442583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8875176779510789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15974432276236694, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3351961282960234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9581310036855981, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7963259151537461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015426225951735484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8216058447951959, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.836449022699594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09069811451642673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9079600943088544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44623915356620847, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5120268435938045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08601050465345095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6889811912669819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03742749468969975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21107833047127933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5901033679286485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6985328222403266, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20195210924071105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09352616358623056, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8299213370062088, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.310334830104269, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6068428760012801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27000909356288627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6598177105597403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3239894235918743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29265915537637754, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20941662185776577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3200491443299014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8693544149001218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022557115697656727, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30319878561454416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.199645389679314, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6906460876783085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.023927739869636033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4814870505153257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7977196477490676, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8642346636518647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9322013996976655, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9745809327164459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4587808079187661, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4568774829262483, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8346893149977574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.63763864469685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40884022693815014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4484042872131937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.42286408852703095, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26033917129746875, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04633427094929354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8374160458366138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6009303013599641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5757347465435556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4003818247020485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5714588057603911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03296676991532976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17015409889304567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6081899974510057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5053628381896933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5410550830326535, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6193233437345194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6257229866219274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5202356010360165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6878127844763571, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5310223293501786, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.016020997953094085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0315512166318348, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3633466405940622, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8332932152088783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2708940737321137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5465181748172101, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5163905631725307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.80951125862887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7716381690262537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6390568006173896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3236448343850744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8397408423716513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5010066203383954, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8799359043369683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6223220929345115, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25537051561032387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.26495555412309213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3504571727424701, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6146718119297263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6065158994052533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6878748003224591, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8735732311459703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15502606796956742, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24474475520605155, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21882694354659948, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6491637705526065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3877218380182459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6916097680506048, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08051889265822254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1418489679610131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2892899051518347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25950657402732635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8579432158194502, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4700387448296002, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8039661636790241, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.39473664897313143, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6482330837397321, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23792394316851295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5625787138973366, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.01283434970433528, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9001731745713983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5850917245909166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6743712264849919, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4686829450465422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7507391584272283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4449950438208319, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8187022747780381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38795534131399734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7692736851692847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.008973066065585567, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21413560124195863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8774937953480761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.520737508144977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1356462977867996, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6719125407374573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03496287943327281, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34475119818857136, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2615908574031749, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48815086642709815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8652462741987557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.015124536143794831, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8728559008883565, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6738297048411128, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5739018536829925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9208261898213859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010992891648734515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04604991540811043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5289724928435964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3559145246465749, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6788516286081687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26100616167924273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31036853966218003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14626760305957753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5213762143822893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42062959659327626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6626419184426677, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33587056818143624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6293128975818854, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5118718906974453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3189469648256713, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4534497070480463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6118695348446537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.036918722073595145, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9858782287658545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8383205807023657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8280155972478058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3493447508849221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.410243665464989, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2695096329725739, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5709791395777919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10062772240122908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2551867462586801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6073749038576579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08661700970252206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42438081209753786, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7365908903604927, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.041470350938842326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1944121631183653, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7074614405097324, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3228796912300238, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6807358870443865, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8627851726313684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09511837033553094, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6350197382477991, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.429297680032136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09417156177051811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3895573095641023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7317468797871822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3059344448936765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7194422394673832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44554064258018933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6661164325563926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2986338983414869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.38729700207720996, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4703888446547686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8967083258571633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28728891196328665, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9963763819216116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5442117966114541, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8060721845240857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5965388044698225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2818608406900798, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6188705288158909, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7711173147162442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3410968922292048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4022977520602702, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.015509034762190455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.258917979383289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1317136025591359, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46427454774692123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3974261995713513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6676209599157952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13856079615098849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6471943733881285, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9998756463094671, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.676927155636492, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8608428062124409, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13161970280539936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5661610103423582, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7080720837133072, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27228653774480516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9348728360421765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04930576729131109, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38865070559254256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08563159412543286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3386347732310131, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913017545651956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3649735988902798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2294007775508502, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6852819012871718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4444637540717793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3483755633449288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46579724355154895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22765100917007075, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0548657515419364, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10317324558900709, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7064375015436632, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4496821950306771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7157951574404837, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20558498772776135, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6558982824080553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3426506679059531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1768512654136769, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25977956572727456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5758804265233068, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9839869910618679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8596561745097253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.456334023267736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4366173225301351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6724002247506569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8666659433625752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5928661903654082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8557780707956995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12428898860769766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21538066567758407, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8617686884038349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2928516409979829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6832390282044432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10967863662149346, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49805805099980627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24286699654307697, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7430577574478148, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17307922435432066, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9975174935747491, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2367162611943625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8097987756552765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7887410395372609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8925478189626146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7870744442053053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9162727157793988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8471799889935596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37348721762041515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8952688430960343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4872956610223709, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06077025228477373, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3378403992602561, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5206740380305841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.34491494531289124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9908781080394666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8388489980853913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1345144482649716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7145879885677857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7996347267821622, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.953212381916406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.686375200463825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9245310403484464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.024938341497180883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9463672849433351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7054941700895927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8078026011635988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07261748222388609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3216526872812757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10193118514488564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7586972066469584, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8766558324523501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7837097375598843, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11968730544670048, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9991679679896286, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14317122214387124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8338553387551797, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2604155577964169, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.36917486263731947, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4288073556288785, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7815322080634057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2849312913429649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.280139074104937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7421514106676057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16657886306858782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17480804054111188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7296753384369399, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.775763456597137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8519562825979818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.00852685517323759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34418676945809556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.054039344678340484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17544250490683244, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.672609695709486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8233130543265761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9883019422804322, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9032564101627805, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7072664760695464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3801510656461, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24059416493154884, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9112282835103933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08372467921464377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5177899302065332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9741019037999465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8737673123793326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7314529056924066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9068369446198545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9638758960053755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15518522355767628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3302770946549689, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5982682205604204, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7981053387501427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37784306104403886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.40875935533392616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16224342696013538, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34119173692432736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9230444139942762, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38580121804830414, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10539924134949441, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18826771516979024, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7837053930352558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7422929827219957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7766258164249951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7770294274749994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4590761439730058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15959002169131575, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.050842752399864466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7043934965804608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5667743620608248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2705025201926301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2712545647443301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8298817832888001, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.00010212076156301819, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.50335094570815, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.32265808564328147, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.025280865070944847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4723287349684022, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6360029283124162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06635422134549085, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3237580074259365, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7294229503788785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4814291515771585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1736060324393025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19866842518693817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28681989239125216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47623199799794724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18654101374439702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2461036660960938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3903549171667644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5784278936735716, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11499777540238898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9599671127909437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4212104628878186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2594193615386615, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04285403709498481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7729314082313798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5573214894034679, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3663105282120189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03590777454169092, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7307244304491445, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2587204976833313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08488499873094058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8908532994669289, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8612521741608714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20632446905917234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6777944251010197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9311574856315645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4462898589263955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8145506388774204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9264663042320396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26020245324733704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5358823941536048, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3030044328046453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5479715141328403, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3345497330706084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31406589367024496, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751103093467341, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.30250444687534284, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27698349465185523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15542439329362812, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2518640382040698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.059163076457503294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7698910461696344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9427591199350185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.01954791211120699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3715339366152157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6052617627048824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41408122249709, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3783078041995773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8875711628129794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4417836257795491, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2562277434095981, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7524291474758351, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35752429212656955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44562572142381374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12272516148332757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7402328305310197, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6478417946006598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.758274999893819, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24829143622988803, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 91
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10018, 10019, 10021, 10023, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10084, 10086, 10087, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10099]
    representative:
      id: 9997
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3787735268276802, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.42066076987363465, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8559888040241925, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3374626740687612, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.48988718204403603, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.1341952972891569, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.704209776585248, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4960777520753952, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.15545631028438556, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.23874640784068224, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7956347174976752, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.26459431516440324, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.833748549163662, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7241661727859614, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8120888159403317, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.019577946996578444, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.025135459878311117, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.26983366074786286, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6838721582272254, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7658962131926432, enabled: true}
  - id: 1
    best_fitness: 2.30798866627184
    last_improved: 4
    created: 0
    members: [10017, 10020, 10022, 10024, 10038, 10056, 10073, 10074, 10075, 10085, 10088, 10089, 10098]
    representative:
      id: 9972
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9758708954954898, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7844841395985485, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4947786964051568, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8314825193694779, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.08915743064527204, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.21916003300983666, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.04701120951269666, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.32869678808998937, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.29727006733860506, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.616177871659676, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.12661284711882126, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.05265118030526339, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9515577758858811, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.24428350238029006, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7042673643022908, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.16634021027674617, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.15473920797165253, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5270759048692542, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9487961386033406, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.824632401067606, enabled: true}
  - id: 80
    best_fitness: 2.9534061065800676e-05
    last_improved: 99
    created: 98
    members: [10083]
    representative:
      id: 9920
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5739025339999806, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.11899946167884079, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6583629080662727, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9457454957000804, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6377425616980217, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7029931360813082, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.28271339578974497, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8226294647676662, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4885961671369756, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5326164034252476, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7732139740510124, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.2135060046395849, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.541081713387614, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9998066265249708, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8036819657865122, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.18285311146634586, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.08233047717671815, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4343437496271254, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.77235488030281, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6407591830647876, enabled: true}
champion:
  fitness: 10
  generation: 91
  genome:
    id: 9156
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13134498047286103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7294053855946434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1730489755492277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2890584532091356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11927986490135645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.004460635344865738, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37538553990623047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5282936172090196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8942265723851934, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9761197270455209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1028768870098169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10844375746726409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.037009943756510344, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6703114964616377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45408453721424036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6003733744305839, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20166810678679914, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7073128509497604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8281307989749216, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.869031993703913, enabled: true}
history:
  - [0, 0.755371037383564, 0.007598998639916452, 0.0751546427074745, 0, 67, 5, 6, 20, 0]
  - [1, 1.9668495263486487, 0.022968757752243815, 0.196745482278535, 0, 188, 5, 6, 20, 0]
  - [2, 1.7357301007146149, 0.019909138383564864, 0.17331826483563245, 0, 245, 4, 6, 20, 0]
  - [3, 0.9784327360638325, 0.01742431027346108, 0.12208668798940296, 0, 376, 4, 6, 20, 0]
  - [4, 2.30798866627184, 0.02321814211626446, 0.22962962030393302, 0, 417, 6, 6, 20, 0]
  - [5, 0.8558497028225114, 0.009659510272244116, 0.08572865463631972, 0, 598, 4, 6, 20, 0]
  - [6, 5.280986602151591, 0.10127235713969039, 0.6082442328767584, 0, 635, 4, 6, 20, 0]
  - [7, 9.011085677297494, 0.12071119298945242, 0.9072016829759534, 0, 752, 3, 6, 20, 0]
  - [8, 0.641887283374604, 0.008582988306813017, 0.066605478978283, 0, 808, 4, 6, 20, 0]
  - [9, 8.047813488712228, 0.08229822431804928, 0.8007203337221541, 0, 905, 4, 6, 20, 0]
  - [10, 0.31888071357164705, 0.0032352442196214803, 0.031724552878691525, 0, 1062, 3, 6, 20, 0]
  - [11, 0.5376954372675395, 0.005538134133442008, 0.05350086717734399, 0, 1193, 5, 6, 20, 0]
  - [12, 0.3758060918973033, 0.004236154623398261, 0.037601492693307946, 0, 1284, 5, 6, 20, 0]
  - [13, 0.29091134775499944, 0.0031704737145672518, 0.028971344604396026, 0, 1315, 6, 6, 20, 0]
  - [14, 5.97924756530601, 0.06863123768134485, 0.6004703909263303, 0, 1419, 3, 6, 20, 0]
  - [15, 0.005158456348493172, 7.401854086595324e-05, 0.0005352205374498251, 0, 1535, 3, 6, 20, 0]
  - [16, 2.093476857767491, 0.029592537240898543, 0.22439691270587056, 0, 1695, 5, 6, 20, 0]
  - [17, 0.15657819926517916, 0.001986165593034956, 0.015885329352911596, 0, 1765, 4, 6, 20, 0]
  - [18, 0.007494835382724494, 7.884620249488364e-05, 0.0007460538149453021, 0, 1843, 3, 6, 20, 0]
  - [19, 0.6423093043352937, 0.011736800400006868, 0.07463193312172507, 0, 1990, 6, 6, 20, 0]
  - [20, 6.990842868317205, 0.07004992885814719, 0.695566986720218, 0, 2097, 7, 6, 20, 0]
  - [21, 0.14634419320786043, 0.0026122052463344414, 0.018418739859954774, 0, 2141, 3, 6, 20, 0]
  - [22, 0.8226619842531926, 0.00834506882185743, 0.08184800388520357, 0, 2224, 5, 6, 20, 0]
  - [23, 0.6418872770750383, 0.0064700671019413325, 0.06386274589003067, 0, 2311, 3, 6, 20, 0]
  - [24, 1.5296686915637447, 0.03765649743060482, 0.21649487154873262, 0, 2466, 5, 6, 20, 0]
  - [25, 0.8253899053017977, 0.012812477713804926, 0.08687383980139501, 0, 2500, 5, 6, 20, 0]
  - [26, 5.702048119007895, 0.07227892237383544, 0.5841027171903098, 0, 2628, 5, 6, 20, 0]
  - [27, 0.010292055095381626, 0.00011041131232971421, 0.0010244060371139313, 0, 2799, 4, 6, 20, 0]
  - [28, 0.12098257106356328, 0.0018450545101327711, 0.01303945465901425, 0, 2871, 3, 6, 20, 0]
  - [29, 2.579787741779776, 0.0325471000266454, 0.26455837564839346, 0, 2994, 4, 6, 20, 0]
  - [30, 0.19924993466173624, 0.0025843603979902896, 0.02019803093629906, 0, 3028, 4, 6, 20, 0]
  - [31, 5.514834733866146, 0.06729233908576807, 0.5550401646840798, 0, 3106, 4, 6, 20, 0]
  - [32, 0.18990025551921946, 0.002524968376292574, 0.019665853787192305, 0, 3297, 5, 6, 20, 0]
  - [33, 0.5566251077622953, 0.005815630231379129, 0.055407257662531774, 0, 3376, 2, 6, 20, 0]
  - [34, 0.0015971970417025393, 1.6247664844808505e-05, 0.00015889804425395302, 0, 3442, 4, 6, 20, 0]
  - [35, 3.183895673137208, 0.048418499878792404, 0.33378316463347546, 0, 3543, 4, 6, 20, 0]
  - [36, 6.832828109346247, 0.1050094029915688, 0.737087434666421, 0, 3645, 4, 6, 20, 0]
  - [37, 0.9075063601729086, 0.010303088330506529, 0.0907197580326197, 0, 3717, 2, 6, 20, 0]
  - [38, 0.00042199117505678247, 9.091002791537636e-06, 5.094344833420771e-05, 0, 3803, 5, 6, 20, 0]
  - [39, 2.6657374168055252, 0.048312677205655505, 0.3373496125721161, 0, 3941, 5, 6, 20, 0]
  - [40, 0.029815397428143674, 0.0003297263524595556, 0.0029753314487724974, 0, 4055, 3, 6, 20, 0]
  - [41, 0.561806614196331, 0.0112080327872767, 0.06982526689767093, 0, 4160, 3, 6, 20, 0]
  - [42, 0.24175695273979114, 0.002486942514089796, 0.024056873208394128, 0, 4226, 4, 6, 20, 0]
  - [43, 1.6066429830709452, 0.01623612407508035, 0.15984899262257954, 0, 4334, 4, 6, 20, 0]
  - [44, 0.0022448948840687573, 2.2755804361103953e-05, 0.00022334831063995143, 0, 4432, 5, 6, 20, 0]
  - [45, 0.375804098418246, 0.004794914457983513, 0.03847906118145038, 0, 4545, 3, 6, 20, 0]
  - [46, 0.0006540579441552356, 1.5447808797995574e-05, 9.102070083527976e-05, 0, 4607, 5, 6, 20, 0]
  - [47, 0.2688477187101235, 0.003055041412181785, 0.02685334983622358, 0, 4760, 4, 6, 20, 0]
  - [48, 1.4323547765933584, 0.014415620730815138, 0.1425099991680085, 0, 4860, 3, 6, 20, 0]
  - [49, 0.009938465809381226, 0.00011106397705696766, 0.0009895643352385935, 0, 4977, 3, 6, 20, 0]
  - [50, 0.1266276289889779, 0.0022703722870383632, 0.014307457286614847, 0, 5080, 5, 6, 20, 0]
  - [51, 0.07201869063461855, 0.0009303941041143947, 0.007307160774003408, 0, 5125, 5, 6, 20, 0]
  - [52, 0.15657819953522722, 0.0029689078305200787, 0.018861673678764432, 0, 5287, 4, 6, 20, 0]
  - [53, 0.004489784666506996, 7.67079867917503e-05, 0.0004791430746706814, 0, 5398, 3, 6, 20, 0]
  - [54, 0.00740352452706858, 0.00013780363696959424, 0.0008527109021419736, 0, 5455, 4, 6, 20, 0]
  - [55, 0.019877357764159328, 0.0002577349002549984, 0.0020143318530717012, 0, 5537, 3, 6, 20, 0]
  - [56, 0.5235834520419893, 0.005237989649984497, 0.05209568047654036, 0, 5603, 5, 6, 20, 0]
  - [57, 2.3342126908290193, 0.029650778464859164, 0.23855239280987164, 0, 5751, 5, 6, 20, 0]
  - [58, 1.7032768881672469, 0.021774553695007873, 0.17535196409930381, 0, 5877, 4, 6, 20, 0]
  - [59, 0.22390090674476423, 0.004512972372910051, 0.029314636433565123, 0, 5978, 4, 6, 20, 0]
  - [60, 0.6421193438341545, 0.01193577259950667, 0.07418500698383476, 0, 6003, 5, 6, 20, 0]
  - [61, 0.3432488258820442, 0.005201047445068674, 0.037819249826283596, 0, 6150, 3, 6, 20, 0]
  - [62, 2.9126137891072053, 0.031562410531896005, 0.28991575487150123, 0, 6231, 3, 6, 20, 0]
  - [63, 0.0007604432019967899, 8.274589813563227e-06, 7.588055637536807e-05, 0, 6365, 5, 6, 20, 0]
  - [64, 1.98624654419647, 0.019862713467136302, 0.19762901093272048, 0, 6473, 4, 6, 20, 0]
  - [65, 0.00011044104516276275, 1.884814691378456e-06, 1.1614131011732353e-05, 0, 6520, 4, 6, 20, 0]
  - [66, 0.9478100553900417, 0.021770087334628676, 0.12806464041504723, 0, 6666, 5, 6, 20, 0]
  - [67, 0.10858345283885654, 0.001093359955482567, 0.010803369588436973, 0, 6739, 5, 6, 20, 0]
  - [68, 0.7828909648276277, 0.010143920658540058, 0.07987283258334402, 0, 6811, 5, 6, 20, 0]
  - [69, 0.3943658956390412, 0.007557829944693544, 0.04662852961680302, 0, 6974, 3, 6, 20, 0]
  - [70, 0.0016879645324934533, 1.702645604935863e-05, 0.00016794080271938903, 0, 7066, 4, 6, 20, 0]
  - [71, 0.00044114403874985584, 4.508287194090622e-06, 4.38888853895012e-05, 0, 7157, 2, 6, 20, 0]
  - [72, 0.06266556629661804, 0.0007836846845462702, 0.00634938069445541, 0, 7247, 3, 6, 20, 0]
  - [73, 3.0415918442928525, 0.03044675483756141, 0.3026316205608062, 0, 7311, 5, 6, 20, 0]
  - [74, 0.5946262262862722, 0.007663505288089032, 0.06135560952621186, 0, 7452, 3, 6, 20, 0]
  - [75, 0.000375129022648711, 1.0329311698210076e-05, 5.069667240748532e-05, 0, 7572, 2, 6, 20, 0]
  - [76, 3.183895673137044, 0.04244622148767898, 0.3248039957030251, 0, 7619, 5, 6, 20, 0]
  - [77, 0.0022555465119656537, 3.57616027145599e-05, 0.00023919059914312543, 0, 7753, 3, 6, 20, 0]
  - [78, 0.49209554934619726, 0.005139380921793154, 0.04897406767714268, 0, 7813, 6, 6, 20, 0]
  - [79, 0.008979569333013993, 0.00018211520370375037, 0.0010967350972945855, 0, 7985, 5, 6, 20, 0]
  - [80, 4.5375218334604615, 0.04703969334584857, 0.4515824708463769, 0, 8072, 4, 6, 20, 0]
  - [81, 0.000375129022648711, 6.7764328622660675e-06, 4.257642704910248e-05, 0, 8187, 5, 6, 20, 0]
  - [82, 6.0556042121781335, 0.14108999986732884, 0.7578682959889641, 0, 8215, 4, 6, 20, 0]
  - [83, 4.171769380065855, 0.1450953240480011, 0.640466796626862, 0, 8315, 5, 6, 20, 0]
  - [84, 6.238553585396507, 0.07910362543779295, 0.6346934802754434, 0, 8414, 3, 6, 20, 0]
  - [85, 0.003007395441046789, 4.756555778581883e-05, 0.00031842708247255437, 0, 8526, 5, 6, 20, 0]
  - [86, 1.8029047903116855, 0.04110890353522181, 0.23885933386653505, 0, 8699, 3, 6, 20, 0]
  - [87, 1.9963158315442158, 0.03238561391929084, 0.23248118420780856, 0, 8752, 4, 6, 20, 0]
  - [88, 7.36591725028295, 0.09003828301530292, 0.7437309964076894, 0, 8803, 4, 6, 20, 0]
  - [89, 6.106113974464514, 0.06318334308205649, 0.6077036658188517, 0, 8923, 4, 6, 20, 0]
  - [90, 0.5847351263517575, 0.006072615663235141, 0.05818565329688765, 0, 9079, 6, 6, 20, 0]
  - [91, 10, 0.10024020173654183, 0.9949646076074028, 0, 9156, 5, 6, 20, 0]
  - [92, 7.404288910044826, 0.08915364139595644, 0.743041725060483, 0, 9280, 3, 6, 20, 0]
  - [93, 7.019095153742574, 0.0744024411918374, 0.6985910242477984, 0, 9370, 4, 6, 20, 0]
  - [94, 0.2171912781194237, 0.00217980433971385, 0.021609537100398195, 0, 9402, 4, 6, 20, 0]
  - [95, 0.0008612891634243207, 9.05709253024403e-06, 8.575980688916271e-05, 0, 9510, 4, 6, 20, 0]
  - [96, 0.07899822213535786, 0.0008441383122261218, 0.007862655487243173, 0, 9615, 5, 6, 20, 0]
  - [97, 0.0030074314904852567, 5.817571203847689e-05, 0.0003594463942801985, 0, 9798, 2, 6, 20, 0]
  - [98, 1.879712440092443, 0.01965661845123077, 0.18699776245219873, 0, 9889, 5, 6, 20, 0]
  - [99, 0.00013431064261456657, 2.25134616587047e-06, 1.4228564176825383e-05, 0, 9930, 5, 6, 20, 0]
# checksum fnv1a64 7f796c55f14e0c0e
