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

rng: 14381836035080172910 2826972022790008159 5216309834308634111 1604314705335415542 9743277244393572967 11986628284168560212 17827137780626536676 9177607344036892726 11916408416273470821 14344610003490951795 3663638786093867727 13753430460133996174 14833712613265975478 11352364788523672054 1576504620435983181 9921895780509187359 1602149961982028310 5693104937808526651 7004192407581319837 6962148345321536023 5439156436410674551 7707624329663727326 4229389618048351410 4050258344541260156 15487341358535423288 11562011076497699898 13159367584635954617 12389624599970552365 1014435388501115083 13976457008075362038 18098247786486322735 17940381185272522029 1850024140258753916 754271494820457817 16205098337528633300 7059480882137527922 17800624728167135830 5795591621196686880 9149264194819159192 9969755916253025682 4976671742682032298 3104126005900627165 7182419206795891510 9382838843437119372 7222609591110821795 14942289811727386812 358861948632310550 15742222672823715215 4863227440139201616 2015794827012890389 16229842682118115419 2931970771765699401 8962275397076179112 12661497252797051733 9045718853264001120 16152185260489071241 231070072499278725 15972984156425346057 17536704157112850001 11909819524573545089 5765599009058200274 4009415591351795319 10184967705217656932 9249135975102388807 5025664959461306747 7206368639133986106 17483624979521851307 16830015581088962451 7584167159498989564 11950338623383655788 12210711592552184947 8143510341626372965 8996696963380831706 15096687228276407496 4207529277908470629 7734715654908743554 4077791235095772278 11400170796579204524 15771447387656509168 8899699539990007358 14137216687687277299 1388970722978077599 16913000511806031508 9300233639902338748 16850215943151952818 1008492615791906156 15148733303248205156 15737273742860353758 5736475596765568398 5986275976609877484 554891201283666602 15686398429670259111 17491625406517344017 4669662331908869231 6165773214859807507 1785063081447265015 17588992360623546489 7044315957904745045 8115633519157594073 10636554633133885667 8177561406009715619 3863571278465339963 17101597966078104880 8474837215753663575 10746187926631348001 17389390102562035752 16883178016054022234 17566510168582694116 9189289832819973561 2829332129819072354 12355630411101047319 5057401715302190813 17321905483078080254 828895741649811637 5761972248534350756 17848702174346741167 10458524849459174511 10180625319623742055 6697738361769111425 12557971685840420346 4533202614094244705 18269354194657085589 2517697892659415699 17766061075947947848 9185440195988382529 8435716567514174912 2063531257078616535 18031692711348090019 8224123699355209565 13759546611673217078 6079786590382730315 15078346023674230750 15725086619859151507 14672247467918085346 12802154383661481320 14441081803745479952 8175862335207493803 2304689693632693548 6898550477311537791 7497767362572799863 3903761426604532862 1333238233315722691 9883776156074996426 16737955071100483517 732997408686549091 3426592040941102812 5100875545074498514 17181623025668154542 6368286924147615786 9749239640554207296 7135641758883798033 18396510472250976015 5945473798024960729 12421373229658035300 8020671279469111907 8229784333765133683 11148389600264913646 4411506529730922661 8008619065538337115 4889115923614003479 3215775930779557701 5501620662826297210 13110046025421341435 2135773028020903930 9713061668254622934 11750083231716020087 2278710768955088675 9509328582691544726 12451777385466948074 3405404709777313022 3649119300542543684 18183249366733103706 9618304831425439023 13123248672160260195 1535998770217552036 3855469551528972570 6175026921286648418 14376624533179775980 4687174941218989256 6329686013209881381 10427865407552649636 15278053609010978681 2549590438648477403 3043709161871709378 9677104894488318225 1499672153544363644 1246471584640217706 10700330944531751425 15608949298893747264 4809652459783150044 11319865576870380131 11593834536093499888 4549709600958709256 5627612371537724588 8142908462724608502 14360753423625137795 13416166238721350072 2392578263398952924 16490303151214907113 7190811235659022827 8441670134201343021 12621779974847546947 16667890642732727992 12294147884600792309 10457468068235826087 8722784488832382024 3413129291341148298 10509800361261739025 13344812807291879538 2104218356158264882 18241650557595687717 5549203745246451342 8175109390553854767 13319219587192169534 2339592604331408644 21534121073892369 14848597492470345316 7201906027822064772 10917628124325800854 3131618705760637481 12744094347169085460 15686488163223667124 5198833971181754772 13171186915252121761 5758601023753350804 7625629618437302597 10049416486739018866 6729842941585096215 3372574080102587709 9040691686714820593 1490171439176821316 17907608402251804014 12297898580164863832 5234555764041270975 11874294677870709008 13302061335609187878 6239961010884392200 12115722707319718493 17150873047421725998 7741240575660859526 11783890513264048373 17449491644785628222 18293981605252269615 8003681731311161911 5376561668140066521 7924485848452751150 14594887996019938041 10596838478518025991 13262580311442686414 2579104237420427271 17185424032866888937 10706630349130644461 13573688169283419424 9758844147348593125 1657901196433103481 12478419083969686217 9218027211514253985 9562613444844679762 3632656751157499093 7632461069905475489 5702198271894338335 18094596974309476848 6161403728006089205 5795669698060344362 8094914713596037031 5031983643357096467 895030525845776798 15374833061084893862 1322092772704227020 4357880566663835662 17361803927541223279 2934502820264736385 4704613210613453911 7005526226929247748 8530300732604425932 5335937870005987542 5676535365941687763 13187546288017416705 143938193020076686 13220599990869333854 17417656344798477536 11371274921165397474 10795491524903254044 1889607186465446957 14550738253466347627 7024772121416427640 1784834580417693784 8914699245756972400 5597337142006212747 3728391236905276797 13543612526705786355 15779651888632678104 16630754354118876367 5972607975475636439 3509396432040431793 5121743516651580822 2499911890438020876 5874371209318643361 2854968631625190322 6751635883216144425 5651663330490249576 16847870503823378769 9959088982215026287 15206553801247915685 13394487433054914680 14003985587741494 1913524779052645249 15692746082874172118 6474211030113854598 10718102366455819570 3225476533781916603 5815286070917177284 105
next_genome_id: 10100
next_species_id: 209
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 7, 23], [11, 7, 25], [12, 8, 27]]
  splits: [[0, 7, 10], [2, 6, 9], [2, 8, 12], [3, 7, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4069723413204371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11910357311316977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9012661506277353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8160660033424609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.004593622463986757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172910987927779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.295303885106163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8240334638559305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.026495689644188775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7634796057527521, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6295037848974296, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -1.5815416841325214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09037799488229714, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20135073565538736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.090804926158682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15235139918409044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0036880095118264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07316860899378125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3150096930265383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5213520514680952, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2038195554613507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9997760361905801, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.590408575313492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172910987927779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03417838104909948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8240334638559305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23749511202387064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.64827163265471, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -1.5815416841325214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24280836049716392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8864717758851115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.305785298695333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3331526988797046, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5535504690333537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9183218390641223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0692103815923941, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24944537146088352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1370984829172124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2341420840290258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4657809528183017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8146536383875351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029620053401712837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8581294651198049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.35346142411170534, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4721455922068738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17308272528789365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9350727129186889, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5529367204147333, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.311219668593953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39330802946974586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1272052205916854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172910987927779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03417838104909948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8240334638559305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7786379687849633, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.49032707056445796, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21523753695206038, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8667148590971734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7922679292559733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0036880095118264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.469568307581626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.505982419317334, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43796448227123175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3908629633462237, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9997760361905801, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8397215234149762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44474712190497545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.852117688639373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2379351125124955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08772020812646253, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.49582702310043403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1656790762786566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1840567653922257, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5535504690333537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9516645209121246, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.515493089728161, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6110259818725903, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2508005790245053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051445595169558184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3899253088064722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7630842682628405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49532003944195313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475183522216003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07417841045032231, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08772020812646253, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.9015391717683099, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.41449415770260245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5689365003841993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1656790762786566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03950763324086576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9815536125372811, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41568482942739515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6447625317833174, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8512997235118354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7805497261906817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2026561022898092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1710562529204829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25342565368801107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5484795104497235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0705966044355747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2400019992818672, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.1872056064273414, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7405936505892259, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17350133640043108, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1148458644205292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6822591438772065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1903809106112637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3616498812417026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1694781521965038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8954579573385515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7469389729081928, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.239271301062569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4739855146697503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35431043194970274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10710326579382146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4635497037834315, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.9063829655858079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09557127720541136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08548194048494932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43646177092908733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8242265416882695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5620647626266253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4104625818979295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07472891732350018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5776645796803414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1228157261894594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3180078123607406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7068480038708743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5334248642883358, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5470342423697339, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4522420928137754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1742922480526297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2221503124040916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6830599532436886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6312604055158688, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.207302480391727, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3589927274378417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1544062909454131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9054366671538399, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.195152877134313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11907596778805252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6661495381754414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.687678618959953, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6816526803314217, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -1.6560437838116684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6188509886316402, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.305785298695333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3331526988797046, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0036880095118264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4924067816409399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.305729935235924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24053898975544002, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2508005790245053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.50539096440593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7928032195623045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6914368557762476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19395247786416348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.045095885041584016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7673146919072413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0446406802373707, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -1.5259225007909418, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7271152213226406, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0457579155020489, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6447625317833174, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38527110546089827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.962201362016519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.50900195089379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8146536383875351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029620053401712837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4287272992894489, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4721455922068738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4146045781952934, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5505889567994608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2952657839407837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.49706569768201003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05494775031450483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8303342401186459, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6214952663618714, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9731743038791993, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1498359942641119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6851497108493558, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3741864804394908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14958508375854257, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.515493089728161, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.417794661125642, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9496911977370066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3616498812417026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051445595169558184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3899253088064722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5618065725350128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0589895669291258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8829494511437017, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.263414501025418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0187538132882128, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9737077971995464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5689365003841993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45887681212759024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0023382423867034374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4739006027857995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6447625317833174, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3616498812417026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9018911035005426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4751100698612447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27337690670978854, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7438187874399673, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13966515615053643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094107327687632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15347424280788058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.029030940048630716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8905265399220568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2397549257834244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5718103851124887, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6603446030794038, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2872211939737038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.808723394865213, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43796448227123175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8080569079263537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.808647365916833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6134809243460149, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3034291347085909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2379351125124955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5030870314093436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6608823150315785, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4048676610211153, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2995855699929952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7369420787640522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0134141130741585, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2508005790245053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.047363861294914836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3899253088064722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16307804579729174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1011929638525346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13711946230856575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28915367328217806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7917310956782202, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.469568307581626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6447625317833174, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19358375065758462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05961416996989133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6210396630765321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5406129380521862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20075156106754805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7823084414892749, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15260525593031593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2400019992818672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9894779777985059, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4927086196106992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3769225800805043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4442553657978083, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9568467573401196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1903809106112637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.289151709884835, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11910357311316977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9012661506277353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35301241999690924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2769041643554391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4152436070714619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.026495689644188775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.204646520634393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13586047279605895, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.7647244434851805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.48079942634701456, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5505889567994608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.090804926158682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15235139918409044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8838985637796741, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9815536125372811, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1259889287164484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3441217551261533, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24944537146088352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8548570678950715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1440274032137847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0486868844228152, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8864185940918176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7821007533273989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1979515909212441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5446572753324364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4287272992894489, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39467224029321446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5505889567994608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2952657839407837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28821131094486163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6214952663618714, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3616498812417026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32783350869563194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37454904740497874, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.239271301062569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4739855146697503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2933808164035019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094107327687632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.014546563613056, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.029030940048630716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9810254774964942, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08713921979506839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1903809106112637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.943148824978385, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.311219668593953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9782301826710815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19317773653386539, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8674682928867106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3034291347085909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5545589144152564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.506225681250853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2039115556024762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08895485908000317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0326170590299495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21523753695206038, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5689365003841993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2995855699929952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9252655319773996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0134141130741585, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3616498812417026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4104625818979295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1228157261894594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4739855146697503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7068480038708743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49882275058198344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2400019992818672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5470342423697339, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.029030940048630716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5841160547745352, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43646177092908733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4784925242723364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7966032157220658, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.937065104096193, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7058977173437839, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6672212867715097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19395247786416348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15990456811646792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9877895809931003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24380386303715437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0237316951188127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6921584935817466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8242265416882695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3059738334440814, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.010164816999838677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3899253088064722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16307804579729174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7546603594766492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.083082145700342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9407329855373201, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9941247602139937, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6268316337659731, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5689365003841993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.364283615172441, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2803155614225469, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32741898857073237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2990551116035243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0652027215898168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6427506745073033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0594956582944648, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5412333520984177, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6836646928515953, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7877199227189546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8789228419887614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9976833009407494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9769215845148853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2677553416273666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6500243588349797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1872056064273414, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21095062063218908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7042875554841848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32816356131087254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34255685238005507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 10028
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7877199227189546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5329980226425186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3899253088064722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16307804579729174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2026561022898092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2226486497490789, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3709189568812693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15260525593031593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0705966044355747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3717642783815964, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1872056064273414, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41229432836648344, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2228642776376035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9422517414724303, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2228497732333627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8513002698678143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3833045735106935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35466713329652666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42410002277280007, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4287272992894489, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -1.5815416841325214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08930987656658451, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.305785298695333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.933938015467578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6184820616013291, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.305729935235924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5212061309740498, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.386165946673257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22096936159219502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2062134220057723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3034291347085909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7101280163618866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48432196264210964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5324086688384784, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2410197981998965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3781683720365513, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6433753953040124, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5430213346656603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3783290642450944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.637135879638444, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7644682627105925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7051946061760903, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3788674542720591, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.386165946673257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6234342202122911, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22186967528372908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7101280163618866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35453928759689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5899406382252033, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7571836223778645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17540442927778108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.410358081862753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3769225800805043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4442553657978083, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9568467573401196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.532188497922343, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.881425894711116, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11910357311316977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9012661506277353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24851126866125978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4152436070714619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.026495689644188775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3420241628794474, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5161411029432039, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.7647244434851805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5051452939844479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5505889567994608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.090804926158682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15235139918409044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5598605243667197, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2031408292517904, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.55507959639196, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5213520514680952, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04617347383556175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8080569079263537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.808647365916833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.237172975952853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029620053401712837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.149383277705447, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.5030870314093436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35829528568034474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023845885348531, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2952657839407837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2995855699929952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4282532488117097, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6891138515368127, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5353312535725983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0134141130741585, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32783350869563194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0028719490009982973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172910987927779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.239271301062569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4739855146697503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13966515615053643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3986339288496217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9996922265571324, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -1.5815416841325214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24280836049716392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15025442861686178, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.305785298695333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.050410143783128275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43646177092908733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1903809106112637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057333466228005836, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9539693826542108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1453651043991116, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1272052205916854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8585841136213581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8240334638559305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094107327687632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4287272992894489, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -1.5815416841325214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.029030940048630716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9627659728186149, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.305785298695333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6248728966077526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43646177092908733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.305729935235924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.808723394865213, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11910357311316977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9012661506277353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09802507351855189, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5786450486443204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4152436070714619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.026495689644188775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0447225054227443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5161411029432039, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.7647244434851805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09037799488229714, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5505889567994608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6315514573161156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15235139918409044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8838985637796741, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9815536125372811, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1259889287164484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5213520514680952, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.590715021162356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9019541507994582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4657809528183017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8146536383875351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029620053401712837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4287272992894489, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4721455922068738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2246129453115262, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5505889567994608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2952657839407837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6803155642557236, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6725535865189142, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5353312535725983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6214952663618714, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2508005790245053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.029812375466049507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17584482716809036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0263608565003004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.865585826085211, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5689365003841993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1517593155138361, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661191904182931, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6447625317833174, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4613117268031628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2983548607158125, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4069723413204371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08998966224812432, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1194140353388547, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1954947875958024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9058812121675939, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6837958459333073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4657809528183017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1558315720642069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172910987927779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.005755155209045577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8240334638559305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6835574401885602, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4287272992894489, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.01516560881677953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24280836049716392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15025442861686178, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2952657839407837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3331526988797046, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0036880095118264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07316860899378125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.305729935235924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057333466228005836, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.065342500068358, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.937693622137048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.884125591851186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8146536383875351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029620053401712837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.057122192496831925, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4721455922068738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.048299030717487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.313069408039737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.552750376270002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3237332358161193, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.965562019982971, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6214952663618714, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1440274032137847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0486868844228152, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6166765839335933, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7821007533273989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0326170590299495, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6605214936431942, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3409337521475835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3331526988797046, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0036880095118264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07316860899378125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.305729935235924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057333466228005836, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24944537146088352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4657809528183017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.031167617383329127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28081245078491035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029620053401712837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34098722663911296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48964235210321105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4287272992894489, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4721455922068738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3444962810458178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5498936249262638, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2729694095716448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20914488781014773, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7951724990208224, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6891138515368127, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5353312535725983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6214952663618714, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16155949438560274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0717184261615469, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8146536383875351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2677553416273666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15260525593031593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0705966044355747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4287272992894489, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.1872056064273414, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13990087522703554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.958892454938014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5353312535725983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6214952663618714, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7877199227189546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3616498812417026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32783350869563194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2026561022898092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4739855146697503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15260525593031593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15096802726078698, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7634871359767456, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.7083008975346365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6256572721589557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1903809106112637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9072406507652084, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1272052205916854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172910987927779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03417838104909948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8240334638559305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9470467764172636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7634796057527521, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4287272992894489, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3434513918208832, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24280836049716392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15025442861686178, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.305785298695333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0036880095118264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8242265416882695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.305729935235924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.386165946673257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1440274032137847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0486868844228152, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3034291347085909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3491724709629975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.034001633572546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8059647739445998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2410197981998965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17540442927778108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9164317410414902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.623611657927586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.28879364276172903, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7323810861390556, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8080569079263537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.808647365916833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.647709222085561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36150560815785804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172910987927779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23484619949142604, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7634796057527521, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5030870314093436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24280836049716392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3332749069705148, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3542234710965046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2995855699929952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07316860899378125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9851516633787525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.612782441841918, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8080569079263537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.808647365916833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1050688838036706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172910987927779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8240334638559305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7111694955577232, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.5030870314093436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24280836049716392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023845885348531, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2995855699929952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0835298794204626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8106413768730487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0134141130741585, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.311219668593953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8080569079263537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5478127968247447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2062134220057723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5064211847253917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8278454529538817, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0680680023237958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9110516266122737, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0248624117644054, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21523753695206038, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2068498947843191, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5430213346656603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3783290642450944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.469568307581626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6796491809934185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051445595169558184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16307804579729174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11220387113385977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8843191276355338, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11963495987574116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3880454368282258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.147211124971459, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09717668294435142, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19358375065758462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.386165946673257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0019923953385623527, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5643304996482252, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7821007533273989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37593428460476974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7784563903215878, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13149170127252144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5689365003841993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5817572148591834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4442553657978083, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9568467573401196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4695783084293916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.289151709884835, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.037029979251631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6786999634155582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1050688838036706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0724688312480644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5030870314093436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7996289185628357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2300377297294548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7998406420573736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.469568307581626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8279497760710259, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0134141130741585, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19358375065758462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.386165946673257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32783350869563194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4750269593969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.239271301062569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13966515615053643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.7756593484329859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4927086196106992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08078457324790583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3769225800805043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43646177092908733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08209326203622624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.808723394865213, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6880990345462088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5359670102502625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0486868844228152, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7821007533273989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34819673008863483, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2379351125124955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2400019992818672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14702382175860673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5689365003841993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3741864804394908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11328661055121661, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5535504690333537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2473573247568825, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26238100281207016, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.264640715209505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2783907576873943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9703868159894995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19395247786416348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15990456811646792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.14711870908344032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7405936505892259, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5111709617627873, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6381367710009076, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8242265416882695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9776136498425239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.311219668593953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8080569079263537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.808647365916833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1050688838036706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3034291347085909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6209724135411222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9895437903411883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2695372580405018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5030870314093436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21523753695206038, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023845885348531, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4439576278786701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.469568307581626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0134141130741585, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22096936159219502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2062134220057723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07668826230374454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8327725276375377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31049431330873956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04585136375429777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2410197981998965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9164317410414902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.530352881368884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5939948840335553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.680361087902245, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.743893166808118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08126203291239675, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3616498812417026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4274223803124901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3833161805863148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4152436070714619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.320883019116387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.026495689644188775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37967025516271813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3485304213404303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7647244434851805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09037799488229714, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5928796426972405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1259889287164484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5213520514680952, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8565268270748019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06288572290543504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8342616966440173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3180078123607406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7227574025305992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7448707810707407, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5100445807957261, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.7647244434851805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9117360793808005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.768242566539694, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4275996887077762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8838985637796741, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2531815456379831, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.207302480391727, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8548570678950715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1440274032137847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0486868844228152, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8864185940918176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.669713819385951, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4286346595704914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5573375302007214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0326170590299495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5689365003841993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28821131094486163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7397449673799676, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13810849168883904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6880990345462088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4657809528183017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.852117688639373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4884974834301204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9874878447529116, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.16531879257439364, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1669141930822833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.540443339361994, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14958508375854257, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5535504690333537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14901420082688144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.515493089728161, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6214952663618714, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7387633633888635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.152340597686155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475183522216003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5358332301024452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08772020812646253, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9015391717683099, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1043455732450735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5329669296880282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7032060188951064, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03950763324086576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3560461171262708, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2695663854493696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46349287588679333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9531661990919991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4152436070714619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.026495689644188775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3420241628794474, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.7647244434851805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09037799488229714, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5505889567994608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0808891878937892, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2995855699929952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8838985637796741, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3897726614150443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1259889287164484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32880442852003117, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7877199227189546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2496488600889288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6916664417787927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7046055758008958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2026561022898092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7441577565682926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8732601068541996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15260525593031593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.025377736385699914, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2400019992818672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1872056064273414, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47476745592408487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9097227249400526, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1903809106112637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7877199227189546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7214868706224418, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22096936159219502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2062134220057723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3227131936077783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7101280163618866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15260525593031593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2400019992818672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1872056064273414, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7067353182479502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3783290642450944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1903809106112637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24481826627721082, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10416211210496515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0486868844228152, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8864185940918176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6078705732543179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9924567836408686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7213438646629925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0326170590299495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5030870314093436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21523753695206038, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023845885348531, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2995855699929952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28821131094486163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0134141130741585, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11910357311316977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36416515408962646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8428416696800739, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6459896097681797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.026495689644188775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5161411029432039, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -1.0115235223441275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5505889567994608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15235139918409044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8838985637796741, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07651670961674001, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172910987927779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8240334638559305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29460876666813923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4287272992894489, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.305785298695333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09187853914563227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27800481810570343, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07316860899378125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057333466228005836, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19358375065758462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8691849317932367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6234342202122911, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3243667170704181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.344606810226777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16263067815672033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.132859193242017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3769225800805043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9568467573401196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2109050376898085, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.264002499477567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051445595169558184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.562404861657271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16307804579729174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3833045735106935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.516790845993231, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6671756407439469, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24431498754608771, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04585136375429777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4052200687429388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08930987656658451, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1517593155138361, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8228396685638018, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2389667423927357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6710048853800027, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6447625317833174, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11910357311316977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8330781587058831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2587775092914524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2355410780865497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4856749303591672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4293807831249906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04585136375429777, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.7647244434851805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17540442927778108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9164317410414902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.090804926158682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3783290642450944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.637135879638444, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1259889287164484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5213520514680952, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23502415371747298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12216806465035318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0748954020208363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8864185940918176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8146536383875351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029620053401712837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0326170590299495, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4721455922068738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5689365003841993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7499452956728363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.30027617976592913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1994826426877743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6214952663618714, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.152340597686155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.129435527507089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15990456811646792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475183522216003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5358332301024452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08772020812646253, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.9015391717683099, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7205045945444861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4666528154946419, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1656790762786566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7831429985874023, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7382471796073954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30739509827448325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8807971973803885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2758988417066028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1592159291455599, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.023013984353696892, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43183917839341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4069723413204371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6468732034371507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3265247077296093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.35241914639890776, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.212204430282235, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.365861320377039, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.034296026679413, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9550904504196704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1440274032137847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8864185940918176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7821007533273989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9607074346935293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3420241628794474, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0326170590299495, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.7647244434851805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45615987357045984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2581298994143033, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9040789757303779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15235139918409044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.057617748904191746, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28821131094486163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6587484823607204, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4102869123297042, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.217513038295678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1440274032137847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4657809528183017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8864185940918176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6734958068274423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029620053401712837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7599741183071089, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8754091837861571, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4721455922068738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5505889567994608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.49706569768201003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6891138515368127, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5353312535725983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6214952663618714, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2508005790245053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5156103636617365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051445595169558184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6916664417787927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6840735313459846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2260154426936711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2677553416273666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15260525593031593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0705966044355747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2400019992818672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6065334583060885, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1517593155138361, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7493991856196256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1903809106112637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0316744869929981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1507031149354423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1107683325267384, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4069723413204371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094107327687632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.001196732490722302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5915062470058152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7534470395331818, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7877199227189546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3179166057973335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6916664417787927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172910987927779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2677553416273666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30347771273435387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7924610616772273, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.333762111007007, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4773271391118288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24280836049716392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10450043030103488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.305785298695333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0036880095118264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6583843155576892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.305729935235924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5652593781237062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4519108672723542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6718641414673683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4069723413204371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03580074025649216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31954400063935506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14829699840759064, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.030534238319934542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7103798374739425, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6890211056772743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8811520276838936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5538397906384267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8146536383875351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6310363325487351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9347305280150362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9881874703032612, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0764742633629545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20619615244347217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49445405706487944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5353312535725983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3176686348782374, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21700635718475703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9012661506277353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1638041004198678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3075586965718429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8404265459414213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4152436070714619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4839897541420961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094107327687632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2400019992818672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7647244434851805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.029030940048630716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0839137020576823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.090804926158682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43646177092908733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1903809106112637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.808723394865213, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.311219668593953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3616498812417026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.206353320563617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1050688838036706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6725629360129466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3289962651793306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.21728901570651576, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13126288849051282, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023845885348531, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9888244049310986, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2995855699929952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06419288583654581, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.469568307581626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16892597758011274, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.808723394865213, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.004240252291802915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9012661506277353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8818270394264626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19395247786416348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4152436070714619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7807454721401796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8691714338755077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3420241628794474, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.14711870908344032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7405936505892259, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5505889567994608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9815536125372811, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5213520514680952, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7063506290455919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3004529560414055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4069723413204371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5137028534139281, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2754888188640543, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4453559059312158, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3922516560902155, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48821805872012514, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.84760123550393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9337743512909571, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8622221334502895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27769535114270566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15990456811646792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.037194012674691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.50826625397743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.14711870908344032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9930537276549649, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5689365003841993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1517593155138361, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29234946508075954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2494843140596527, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.130304024303441, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4699211395758866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051445595169558184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3899253088064722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6844215349013524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38445425337956063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.018953191507429135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4915793726399869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21523753695206038, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1005135562493094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2995855699929952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0134141130741585, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0522576651761784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8493053846106712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45557816396150524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3999572543641059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4069723413204371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7865228315124034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5862110862906278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10808895044000422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62003015351099, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9816615503383447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7590054988893529, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848409139590096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24406737375166254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.916472651172369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0725926375379988, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1345572631564844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4553955975909043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4287272992894489, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.004426979746337767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.009998546965513944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2729166586793297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8732875463422001, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4368186384088486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0036880095118264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07316860899378125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.305729935235924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6214952663618714, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1272052205916854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172910987927779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8885680682087491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475183522216003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5358332301024452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5793766365531866, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.9015391717683099, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24280836049716392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15025442861686178, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1656790762786566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5159319747865159, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03950763324086576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.778857191768505, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24053898975544002, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32615878959861544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.808647365916833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1050688838036706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3034291347085909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8507825498904467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6545208402937801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0033997262144094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094107327687632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5470342423697339, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0759733985579605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5573924598899254, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6619808667620944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6830599532436886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6312604055158688, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.290808691406565, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2508005790245053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8596791044268214, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3899253088064722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16307804579729174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1022991978306655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5063627198101759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8283261976341731, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1517593155138361, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6447625317833174, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0646325234281937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30175466183251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42235848263075343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8918005171810359, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2026561022898092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5068390749445496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4208121564186281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.026495689644188775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0705966044355747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5161411029432039, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.7647244434851805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2450050126003485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41229432836648344, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15235139918409044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9815536125372811, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1903809106112637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11910357311316977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.068831903871267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3386964714618794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3409085272820869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5205207407623527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4152436070714619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3713660056798733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.24111346960871877, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7405936505892259, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5505889567994608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7486171304608802, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2669656774321573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6919052813223123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5961548254101314, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2364073718878652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.152340597686155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.874861760137801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8885680682087491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.381586373559214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19604736115546947, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -1.0184044739226545, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47166468950461865, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35782225709680393, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1656790762786566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5904186925288708, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08126203291239675, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43796448227123175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6880990345462088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9997760361905801, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3899253088064722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5195998450754595, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09352356014842989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2379351125124955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5161411029432039, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535508213109021, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15920030697088933, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3741864804394908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14958508375854257, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5535504690333537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6800010627887851, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1259889287164484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0495656341258148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1272052205916854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7845879588081408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1228157261894594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5578588920674066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7068480038708743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7634796057527521, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -1.5815416841325214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6113749305144995, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3331526988797046, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6830599532436886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8152273626865123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.156114058944773, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8545642039615597, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1729665428280294, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051445595169558184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2228497732333627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16307804579729174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3833045735106935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5572665727496418, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04585136375429777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5679265810672041, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08930987656658451, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6551403508649193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.680361087902245, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1562572687497641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08126203291239675, enabled: true}
species:
  - id: 0
    best_fitness: 1.9770175440224018
    last_improved: 7
    created: 0
    members: [10000, 10002, 10007, 10008, 10009, 10011, 10012, 10013, 10015, 10016, 10017, 10018, 10019, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10031, 10034, 10035, 10038, 10039, 10041, 10043, 10044, 10045, 10046, 10051, 10052, 10053, 10054, 10055, 10056, 10059, 10062, 10065, 10066, 10068, 10069, 10070, 10071, 10074, 10075, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10085, 10086, 10087, 10089, 10091, 10093, 10094, 10095, 10097, 10098]
    representative:
      id: 9982
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.40158562864965697, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5975705815801686, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.1114120988876397, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.14214254874067955, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7679523257094262, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7052090144883544, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6200140675256964, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.14679210501021311, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
        - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.09882125651478857, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.8961163542378154, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8351930653290744, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0068787986551642, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.2777238604557928, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.4974200631255836, enabled: true}
  - id: 195
    best_fitness: 2.1088553978222193e-244
    last_improved: 98
    created: 95
    members: [10005, 10006, 10020, 10037, 10060, 10063, 10073, 10096]
    representative:
      id: 9986
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8784563291902374, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.32783350869563194, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.239271301062569, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2432846607248926, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7068480038708743, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8621902581251233, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.49398436052416345, enabled: false}
        - {innovation: 11, source: 1, target: 7, weight: -0.7805759210043235, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4808186685487559, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8391736093746109, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 197
    best_fitness: 0
    last_improved: 96
    created: 96
    members: [10003, 10004, 10033, 10040, 10042, 10049, 10072]
    representative:
      id: 9960
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.9904938359234765, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6916664417787927, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7679523257094262, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6026900619888593, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.475183522216003, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5358332301024452, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4397625686427598, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.2498164782231468, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.8925634047383775, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.040185636232240224, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.524807933092868, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.4974200631255836, enabled: true}
  - id: 201
    best_fitness: 0
    last_improved: 97
    created: 97
    members: [10014, 10029, 10048, 10057, 10061, 10067, 10088, 10099]
    representative:
      id: 9939
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2471603838253758, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.774264928977858, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6916664417787927, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6367309216111768, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.19671129782251434, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8937626535401243, enabled: false}
        - {innovation: 11, source: 1, target: 7, weight: 0.4397625686427598, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7405936505892259, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5515163121139404, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.024621563052758755, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 203
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10058]
    representative:
      id: 9910
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6858938488525061, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9003613081107777, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.07687818703947563, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0943926553705876, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7068480038708743, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3094107327687632, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
        - {innovation: 11, source: 1, target: 7, weight: -2.4210211150643377, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.17540442927778108, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.3182056390060015, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.16672532468868329, enabled: true}
  - id: 204
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10010, 10030, 10032, 10036, 10064]
    representative:
      id: 9920
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.11910357311316977, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5491821135323276, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.5846760999260692, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9234746622592038, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.40777275360230264, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6548686757535185, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4178056734781035, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.26793916156125386, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7870880267419804, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.08772020812646253, enabled: false}
        - {innovation: 11, source: 1, target: 7, weight: -2.378453912718159, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.14230141656715817, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1361194762893212, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.3777556676124396, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9815536125372811, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4979764256563617, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.00270391321063, enabled: true}
  - id: 205
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10050, 10084]
    representative:
      id: 9955
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.06122273406519238, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.1429612417062862, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.239271301062569, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7068480038708743, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: false}
        - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4808186685487559, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.5627930843013425, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7942107054075247, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.038236725438652, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 206
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10001, 10090]
    representative:
      id: 9964
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2454487468190156, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7351790590723052, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6154116246814685, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1709825179664588, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.218953461006941, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0027242019161409, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4834575864933932, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.368762942903644, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.3034378406693086, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.20755575072207083, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1585151744646458, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.415851640675332, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.0712423430386293, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7960878909474942, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8957459732057473, enabled: true}
  - id: 207
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10047]
    representative:
      id: 10047
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.386165946673257, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.1440274032137847, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0486868844228152, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3034291347085909, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3491724709629975, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.034001633572546, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8059647739445998, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.2410197981998965, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.17540442927778108, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9164317410414902, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.623611657927586, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.28879364276172903, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.7323810861390556, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 208
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10076, 10092]
    representative:
      id: 10076
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9550904504196704, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.1440274032137847, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8864185940918176, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7821007533273989, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9607074346935293, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3420241628794474, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0326170590299495, enabled: false}
        - {innovation: 11, source: 1, target: 7, weight: -0.7647244434851805, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.45615987357045984, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.2581298994143033, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9040789757303779, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.15235139918409044, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.057617748904191746, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.28821131094486163, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6587484823607204, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.4102869123297042, enabled: true}
champion:
  fitness: 1.9770175440224018
  generation: 7
  genome:
    id: 709
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4069723413204371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
history:
  - [0, 1.2556157205792473e-118, 1.2556157205792472e-120, 1.2493218678099268e-119, 0, 52, 4, 6, 20, 0]
  - [1, 3.47921205456171e-52, 3.47921205456171e-54, 3.4617722853188154e-53, 0, 153, 6, 6, 20, 0]
  - [2, 3.47921205456171e-52, 3.47921205456171e-54, 3.4617722853188177e-53, 0, 217, 7, 6, 20.01, 0.01]
  - [3, 3.47921205456171e-52, 3.47921205456171e-54, 3.4617722853188177e-53, 0, 315, 6, 6, 20, 0]
  - [4, 3.47921205456171e-52, 3.47921205456171e-54, 3.461772285318818e-53, 0, 400, 5, 6, 20, 0]
  - [5, 8.653462566533039e-05, 8.653462566533039e-07, 8.610086541172773e-06, 0, 518, 8, 6, 20, 0]
  - [6, 8.653462566533039e-05, 8.653462566533039e-07, 8.610086541172771e-06, 0, 600, 6, 6, 20, 0]
  - [7, 1.9770175440224018, 0.019771040786480672, 0.19671067514201007, 0, 709, 2, 6, 20, 0]
  - [8, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 800, 3, 6, 20, 0]
  - [9, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 900, 4, 6, 20, 0]
  - [10, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 1000, 6, 6, 20, 0]
  - [11, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 1100, 1, 6, 20, 0]
  - [12, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 1200, 5, 6, 20, 0]
  - [13, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 1300, 3, 6, 20, 0]
  - [14, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 1400, 3, 6, 20, 0]
  - [15, 1.9770175440224018, 0.019776427590601497, 0.19671014339483317, 0, 1500, 5, 6, 20, 0]
  - [16, 1.9770175440224018, 0.019770176148218434, 0.1967107618530114, 0, 1600, 4, 6, 20, 0]
  - [17, 1.9770175440224018, 0.019770175440224066, 0.19671076192416703, 0, 1700, 7, 6, 20, 0]
  - [18, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 1800, 1, 6, 20, 0]
  - [19, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 1900, 3, 6, 20, 0]
  - [20, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2000, 6, 6, 20, 0]
  - [21, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2100, 7, 6, 20, 0]
  - [22, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2200, 3, 6, 20, 0]
  - [23, 1.9770175440224018, 0.019770176995095524, 0.19671076176789715, 0, 2300, 7, 6, 20, 0]
  - [24, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2400, 6, 6, 20, 0]
  - [25, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2500, 6, 6, 20, 0]
  - [26, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2600, 6, 6, 20, 0]
  - [27, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2700, 5, 6, 20, 0]
  - [28, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2800, 1, 6, 20, 0]
  - [29, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2900, 6, 6, 20, 0]
  - [30, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 3000, 9, 6, 20, 0]
  - [31, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 3100, 5, 6, 20, 0]
  - [32, 1.9770175440224018, 0.019807767882090113, 0.19670733932525586, 0, 3200, 2, 6, 20, 0]
  - [33, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 3300, 2, 6, 20, 0]
  - [34, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 3400, 5, 6, 20, 0]
  - [35, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 3500, 10, 6, 20.01, 0.01]
  - [36, 1.9770175440224018, 0.039540350880448036, 0.27678245616313657, 0, 3600, 4, 6, 20, 0]
  - [37, 1.9770175440224018, 0.019835799728342433, 0.1967052500508818, 0, 3700, 6, 6, 20, 0]
  - [38, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 3800, 4, 6, 20, 0]
  - [39, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 3900, 3, 6, 20, 0]
  - [40, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4000, 5, 6, 20, 0]
  - [41, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4100, 9, 6, 20, 0]
  - [42, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4200, 6, 6, 20, 0]
  - [43, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4300, 8, 6, 20, 0]
  - [44, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4400, 11, 6, 20, 0]
  - [45, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4500, 7, 6, 20, 0]
  - [46, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4600, 9, 6, 20, 0]
  - [47, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4700, 12, 6, 20, 0]
  - [48, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4800, 7, 6, 20, 0]
  - [49, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4900, 6, 6, 20, 0]
  - [50, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5000, 6, 6, 20, 0]
  - [51, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5100, 7, 6, 20, 0]
  - [52, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5200, 7, 6, 20, 0]
  - [53, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5300, 4, 6, 20, 0]
  - [54, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5400, 8, 6, 20, 0]
  - [55, 1.9770175440224018, 0.0197701754405902, 0.19671076192413067, 0, 5500, 1, 6, 20, 0]
  - [56, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5600, 3, 6, 20, 0]
  - [57, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5700, 8, 6, 20, 0]
  - [58, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5800, 9, 6, 20, 0]
  - [59, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5900, 5, 6, 20, 0]
  - [60, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6000, 7, 6, 20, 0]
  - [61, 1.9770175440224018, 0.019770175440224063, 0.19671076192416703, 0, 6100, 5, 6, 20, 0]
  - [62, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6200, 6, 6, 20, 0]
  - [63, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6300, 5, 6, 20, 0]
  - [64, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6400, 4, 6, 20, 0]
  - [65, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6500, 6, 6, 20, 0]
  - [66, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6600, 8, 6, 20.01, 0.01]
  - [67, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6700, 4, 6, 20, 0]
  - [68, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6800, 5, 6, 20, 0]
  - [69, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6900, 9, 6, 20, 0]
  - [70, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7000, 4, 6, 20, 0]
  - [71, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7100, 7, 6, 20, 0]
  - [72, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7200, 9, 6, 20, 0]
  - [73, 1.9770175440224018, 0.019770175440224177, 0.196710761924167, 0, 7300, 6, 6, 20, 0]
  - [74, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7400, 2, 6, 20, 0]
  - [75, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7500, 5, 6, 20, 0]
  - [76, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7600, 7, 6, 20, 0]
  - [77, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7700, 8, 6, 20.01, 0.01]
  - [78, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7800, 4, 6, 20.02, 0.04]
  - [79, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7900, 8, 6, 19.84, 0.01]
  - [80, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8000, 5, 6, 19.88, 0]
  - [81, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8100, 5, 6, 19.56, 0]
  - [82, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8200, 6, 6, 19.57, 0]
  - [83, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8300, 5, 6, 19.48, 0]
  - [84, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8400, 8, 6, 19.45, 0]
  - [85, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8500, 1, 6, 19.51, 0]
  - [86, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8600, 2, 6, 19.33, 0]
  - [87, 1.9770175440224018, 0.019770175441246166, 0.19671076192406428, 0, 8700, 4, 6, 19.26, 0]
  - [88, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8800, 5, 6, 19.36, 0]
  - [89, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8900, 7, 6, 19.44, 0]
  - [90, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 9000, 6, 6, 19.4, 0]
  - [91, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 9100, 9, 6, 19.26, 0]
  - [92, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 9200, 7, 6, 19.36, 0]
  - [93, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 9300, 7, 6, 19.33, 0.01]
  - [94, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 9400, 6, 6, 19.34, 0]
  - [95, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 9500, 3, 6, 19.34, 0]
  - [96, 1.9770175440224018, 0.01995828171559222, 0.196700760247052, 0, 9600, 8, 6, 19.32, 0]
  - [97, 1.9770175440224018, 0.01977017544411859, 0.19671076192377587, 0, 9700, 9, 6, 19.6, 0]
  - [98, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 9800, 6, 6, 19.61, 0]
  - [99, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 9900, 8, 6, 19.52, 0.01]
# checksum fnv1a64 a410fac1bc224427
