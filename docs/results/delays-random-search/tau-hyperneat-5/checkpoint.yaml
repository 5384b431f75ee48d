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

rng: 17636160897332738965 5919319625395491959 18058950306522589831 9974428065971018756 136622980743262754 13217993092862728212 4183379848311200607 17841280967463004474 7037205464966888145 8855425641892715016 421997840609662791 11423445192463610748 10366379047621127946 2910579412216695599 5423840247943997533 7143210048972012370 8750122767995006526 13550953127058391426 14320075819165339747 8153272745777811437 16860337656753901860 429444891046808741 11245608231573037344 215925312007872106 7698570262426829266 9158786629070670304 6968071723004963421 14931095286407678894 8634326302006146589 12160432983458417366 16311056928255817703 11569949061269073020 1173885650523640701 435226960003157124 18019470521625357819 8240434454011685430 16392788729095120109 12254617706299283548 17652482299829670846 8594365583559612787 15179339892666909164 15950975529757770954 127326304385537886 8498818708029362301 2091865623662422795 5742153872604020437 2858168107878796752 3044872795419865179 11834591919559484415 9579363573280531787 15105106561343081657 4131829014121417372 14324288939944685939 1582239695927218155 11880535520256843034 5021087139175171813 10024611148488300117 12489257074871889633 9183890345631824116 15965089833783002724 13813089619848452668 5903804040262214798 8063838908535240415 4822011846441753076 10688185065366173554 9581726636837554201 3366838509066541597 16286950995926893085 5579826755329026489 6906231580362012910 3610815531447546893 2112141369292491352 9942311893333736873 17047091741903195432 1325696047686546433 732755301130318855 7971820517296783280 7138582153602507717 3666174294947345066 5917602075493431115 7178141425994100852 11086675523991267629 12343018046160204973 9562017659245500301 6849608136779125829 7023724254135832194 16628733033152778382 13507489629248978656 3181333910541497763 15799979472646635502 2673015211344736777 850429603552885816 15852502080660406756 15927678551369349733 3926280021114772522 6175569727568770079 14995623482030724577 16547347449598133293 16399426165019334586 6842907131222847869 5419239190114139644 12850902665647579855 8615127457165218343 13934495874250384356 6434581252880072549 982015557649659636 5161983625121444478 14494170906315167564 9579511849621476761 18053693198380529671 5795550188687732835 12016118269862776454 6722053211503857538 14090666116039375219 4770918229543782237 5260170990393923266 4398383640962536816 2494258821123175696 4422752392618372381 900362824058351862 14952546658179122251 701158104076583223 2377187003812556052 16398694479184853838 10903026690492184726 11095481765346750873 10590220085395808039 1228927512469198012 12348635922390553871 13506524060391060188 5329943203421133198 16344796702177057150 16270879773834801765 7004939431593386773 12889270176888017516 14702004759190326062 15431942552671651170 2240641239293925387 17592403481027476319 5764097720484352736 3525258466374976254 5853584369005107971 17957965134289807756 7609639585707861472 12023965409369648981 3242356266276454555 5874454194636326187 9712758601935027726 6106803954225004688 11663401625774878577 3840194532019617806 17589374793246434094 18280954059589899685 16653240464901247207 8785752478017620338 14290364625076603428 772557043326134692 15248628863053161367 6428200127427499386 14477378559448388172 5460721214994433768 15703493635916924976 6178735020460326961 8146107510148276999 10222646504830086610 3661238720315734156 12810072958752384208 4478372888427881483 12722707049995155834 14712013387197080298 7905708835954478865 17580548391607104745 10242482489857619884 15345602647709247224 10866878725675883743 8821569991956247046 13825750389196576180 2209948359948512372 3021026228223517482 9931552038829869365 7216009938194507436 5921898558457212724 311156410097804258 624518964053791342 1815989626433271360 13904916181455509092 11727118146531947867 10278004270683354271 2096651703686810807 7649579488668366078 2931483418114024040 4879948469906380727 14144045419282467331 4057972297131821215 12790728839367449911 9832840305044816774 10456758944267225897 6070165256175086033 18386084821992557985 2295826872079941984 13201745870781312213 9707713047165729935 17816268081954634409 3243654437697875750 6564539372018559796 15343653839377632002 6511954479708823561 16381016509773078363 5086212617584854711 7387900023083950461 13695298332834701421 10469934212586795166 8059815476999608498 13365191667420414646 10793162238561172824 11645500504718451097 6094796474685111471 13238708686908791000 3187757899113060676 5123987062246720140 7678785770937220919 2122943789742217768 10319308981424495102 448446034783263308 14060478932283445628 5332507339123319597 16846340222786662881 6149802289713631273 3150719356511370969 4836635398447806569 10867495680236389008 7487551951898556685 16667785447026307044 3118701961626892424 8735819043868092022 6263861996829815466 3648953666484727408 495215960174480266 6717670960412104814 327512225243891354 5327879728367462511 1177685206456212669 8799653439701270023 7771354586125551163 4306267032697997880 1816307950276874051 15568450900847793539 3290896461272576108 18076938760809197410 14692820158183338408 14450249505379555070 18352037622955735697 7642348979227064160 611419063482243960 1222802844277636783 8082855413434826942 2317116224082054259 18013896878663981346 3568439305730080292 4322578768023100212 404753819667689310 4373874826670964735 4073029827390038172 817069966262856274 12393498888101031379 1076678500199022258 13011227634314495140 17551043474280299776 14096215794318009029 43377706792230532 5193853251231289191 14325542819250177178 3375606611192745816 13401712804495001866 16133016576411817721 1518898534349777132 7765449664388388621 7712751683088270183 15700200992486098986 207408612470461366 2654528397053632999 4626294992579327073 2490734971416897661 9278592741484043367 7302580839139571472 14030513783952456624 9803352923559135662 16061405738273433052 4103325722575686158 7170957664610883128 10304479694648833821 9052960929546766741 17765702524314565001 14968507897514450617 10087862460954986808 5901040173215143840 10733559885922079339 6642156047622046991 7685412519117629831 8525840347056028440 3111643278325894779 5661673930117768423 15458964417330214060 4031184639134042168 12232600883322164346 3012037519791972225 5997127378416464515 14281951607654223814 14255309213716871872 9972550686107730012 12157065859860622379 8146741426349846023 258
next_genome_id: 10100
next_species_id: 74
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
      - {innovation: 0, source: 0, target: 5, weight: 0.37431936564395074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49250834447365155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31452165947338484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5555619909380853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9243933434810971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0715456452347234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1275387105376189, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2597588263105701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28292744924310553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3946159548121535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43431624616911724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13620920242571222, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.01440314295771028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8786214200869116, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.003148915643680361, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.406277008161843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8313940405133846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5274446797664221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9206128829689872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7220261518868949, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.39736367920837656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7388304498052214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7677464196638415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6450993755152301, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4607679577819275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7261532094899454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8044674486017629, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13303722555660835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04698702111006581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.967702761142214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1376415591740323, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7989722635520551, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25359337195209375, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7655236577230129, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.26231429809012585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7673960519835337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7879934659925714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16153988692674814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43958912901962255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7421006824453975, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7862908918822724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7584508864667401, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3271618883661489, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02688330248735138, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46092433853020776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36983364168017063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.794004910575866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.355500000966424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7307703451058452, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.437230948711709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4418647151314383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.922317062044967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.41906131034178196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4104855972243746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.31918321864609456, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.992715458069868, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5841586659059641, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6597628519352394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03583304975460844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18869913466976707, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6481931427711412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6585954927612576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17173944757550252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6640231167275963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06161071589211509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7692150450709301, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25527237164052097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3755795782509399, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5366845007263961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3550737212643462, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23839969308109565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3326890454550109, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1432357027957596, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4581789056424159, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008354749028007813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8677777048239197, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8867647391123932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.025542463074186283, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9640966127539952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8808260325824913, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9620203075997351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19659308577939516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20223485254058127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5664146898762785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.759286143571511, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.949226091797766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5214236693046777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9890732562495297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6464951409588255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7803296501112855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7312999271135778, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.014640949752882548, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15929839362247655, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4617293685333541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04858225379012482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7576706452915136, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19327705763159786, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.025984675971462146, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.016773724089037545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8804102003490164, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7954495050501458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8574142486020933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.668268283952894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3000409651912359, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05106806628990723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1700542839230006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33274381546325116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8866737659203028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6428258658903405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9543845126964527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3751275844743269, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7246158599295653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.672049278771222, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2189637240012996, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6926596644370588, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0712646751749415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5192198317629935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16417181711893325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8521886021908616, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6746824668452298, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5293614665189192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5344512365873624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5163674172503898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.882349012668048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7029845032808844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4655346958048412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9204025891874441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2651663800037296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10658426711814517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17346869999862347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1262857415834806, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8205089854670728, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2267777908114117, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9210418773653481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9230761937804766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06383513878212121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9403904362235105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6729380546403179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25755100797550967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12505891808141234, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5902913068319029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1285266438752568, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17959355106609887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09715162456654425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7057736707264946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24828247285558636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4708168243683024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5819764405974155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05761134011842195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40083704683117705, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9474584083607693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.23805712263226475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.77476883515181, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8592125929948504, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29384209524708793, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.60353935476949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29920841128731057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33767315243078655, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3366584147644671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2109310981409127, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8179817555164539, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20108154200371287, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49455690160870014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6603294060396465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007802134368870561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5364885653101623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3418428875160402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9270648805574224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5023021371168426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25599794547547017, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8899664248918371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22926193709270604, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8367223668216413, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8714597638530839, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12846973529427297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9404859379595631, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7909507557822442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27282555970290523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41082649270683724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9582574509868766, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.12351257745792732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07822335290146865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2021350436965259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19725482597253574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7003504090669292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4922730753114606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26652638033556975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17821036379554078, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9838748242659476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7485433760926128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23151467661058578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08339165798576054, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8781212100910134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3053034745277219, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2514501220026315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31912541957130935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2474912685895636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.53727644735087, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14777481832574768, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5000646368373345, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7757402702965546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5018210673446741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4875802262915958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7273973398775126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27332279425181705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8622742257858194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37200367932262335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8670937602240305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5655710448737565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7692164825173187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4643462045472522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7294845811527704, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5523587717240426, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5127772511180935, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.484733563829703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4000135532725335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7634963033351525, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33653644666527427, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1479847710483675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.783422834938643, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.19615086322810416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5650976637549847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3050028458253433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6973388444502684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8999705981655839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7055093529316332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5282200077443158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7123188629647168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8119797489620342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8514317918992449, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.872576127969297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.35409868178496473, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8452541147469208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13981697077573507, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.584016590799346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.049782784259447155, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15644459550267587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07166331079523047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6017537590514714, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05784690025766981, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7586475381894462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2833319451004126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17481222923113493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10075287379371223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04674483804503393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43114201253363316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6600841119407552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9731926665763027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.322559211670431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0861615850495101, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28804461113287116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9032281464989156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25768622949218933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8607427161190946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8325019313605315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35900087760182164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.199279807166993, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5602095465269896, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16412570703796647, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36968743815726324, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.47669625487829337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6209206447528446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11589857835897743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17975301669394583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9244965693445184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16941138890114749, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15631721210062333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7557454894319462, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.861342251739033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6339783555776035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24763361721668842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5874175864827031, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46634903418953333, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5272321128666309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05248682108649261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1764571804745021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7249458704783289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3909107652703887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8129856023919964, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19627578545840052, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9045037244749476, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8110087806410624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5590672639244156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.759167393473098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49736185630565166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7083038718865273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2710735864321012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9401147784527413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4531267620239159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.866152712083623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.596370298302145, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6406535195657364, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6488794264642239, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.015497457593930841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13154911807047442, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7530417399935143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9116102109105408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3268551272681288, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21782577101010148, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9968037237374958, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.302906194923634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6449689519196635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9918329295595139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5482007095398007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36012352205354814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3904090803920899, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.523050912670534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17224640591229345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43525807698414365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27202531397372853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5550777731086172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9993080649733257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14735306873378384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.897653654348268, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9135261255788463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20380124125666854, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5870618972181951, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9921911933708134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5934504312238267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6645279623247728, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9117720192861414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.687821196270131, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3484040016491534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.017080147674312318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6258064542693389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6589142385389717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5250557517221912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6044903172351661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5417712777706323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4695898693476075, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3532228094587815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31466944619636017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5632471776695864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9133376976215342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8035190660619334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.526067119229167, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.942214251648885, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.753019637337329, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09127888692261732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4002744145970696, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.009190734626008723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17413507394489525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6730142046663525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3217245334902934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9277482052654751, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.032524120858272054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5304800543113548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15458592970050233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7223897129836847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11895135280720237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7843096907044829, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.630939122516808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15405875123999957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9752512520072902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.052701513885441864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.559091963871293, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7944213790740506, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09406633199286873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6416311164903341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5288811603446097, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9484693247212825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39940127498178346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0995903595164227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.948439162618804, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9262712993838862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21860794547974294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5491328451844113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9713405967641675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5074402544379175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1868330575946231, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.043346736023915255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04645889410496684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4860282176319932, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14195779127186414, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11509649937781208, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7801230374837542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38705037070436155, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25732284707329334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.259139070976768, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4685560306301513, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7144571381252025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6620374946848493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9873770898155247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.593300921151575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5085496067677278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6799138774537956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7750250655824702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9054135243980972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4476932168985279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7403782322384325, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22721096939319296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5440752484094356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6505107838978423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.921008113870631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9866586933352175, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26575693765621944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5713015301990316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7474487781773176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9955299518466991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16879448517321927, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7949935261075662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6118749041947957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18751484574731125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6414465585725915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5475909337764484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.466546936687825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5074631585711094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24464854149683068, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6805249464193899, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.020284084444350148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4628663911145945, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39610344606080994, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10242874483477404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.613606543796573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4822926057178971, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7332320821574625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5994388024345978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.028547733432980227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7839453067716167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25224406896276275, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4856642060397991, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7738339582385543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9870962931722631, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6012432531210128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0996831287885187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4585630301348591, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09330801273585054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8898567463738347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1667382060369793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36478505742429657, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18551628975735124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5294428029585878, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6399322958339586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17268398926209994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6265646250909542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5133872680420992, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9417750603513311, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15078225345386764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.175729604960281, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8328048436141873, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.2091546620753708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3917159042892966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8388360266359118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4445447330990231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9116312019638355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44006159756671037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8877864553137416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6582706327293968, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6992746734295743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.560981705300464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20265796239454614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9631974813487316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.863791086671585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21188711994274922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5372680074056826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7228967944931266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5401089661711107, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29385373256377845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6204698062787675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18889571286617857, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.03881690483144418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13036412480879234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1552796302362116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5465594502695756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33798519937305294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9464684231260334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.756257984754495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39746647916400457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8739201229316556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24811421068482287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5099939043159154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08326023857431664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8657207422304241, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.021863613038488383, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16310294195692365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7019732496620483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0846388225677166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5496344998607992, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.541323808732388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.43172784886795035, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.20479465927983886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5289735338144956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6879461795616679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7036778632305083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49019547683491616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27138960560742764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24725875548581722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7464020626572161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.553114553846811, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8977920841588418, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8816577882066725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32688810074230656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.32815992376408754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.92978684895258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2723744359001179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.00041594668154432135, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9044368110836087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18763509377130716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.89177184999115, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21785573666543034, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.14062464762405202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7200433659755741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06666061755573605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07697858196165974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42170806184546805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.831833094600116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6649721482056425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9154854359348239, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7282105393061225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5921949831576039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17409976592864917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8186728288484653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5427200440561997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4002871600984277, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7629671348061449, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17291178234109972, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33402082651425724, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5157830765480942, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4512577725590836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10828150062313457, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6456161491365751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43727910852107255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36496094969558457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2855723281866127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14940066284053422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8669091257549473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7311651110887469, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4924802861288704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3321271313468439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.609023269514966, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23227805838890436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09473491037780946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6770182444454191, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.47518764137538017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20747648077142777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9003772201359492, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7209072548839128, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.750284156744683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9037276643050267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5577614975090845, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6279611645240937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.531493364940121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2938282308804312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9780061876677666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5789705886117684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7191278868471627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9259551764445235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.008640336196038767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3733100832911116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4171600529776518, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36313805365734586, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7388262625143833, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6961339355799516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.47054867426089886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.73336193261872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6811545966830361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9760806794041683, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8129132776712045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7620424986783998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41065547685236736, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.07414709206224512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5599961730951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16531930209717682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.418813453929469, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24326911506620497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.521410864091171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34011931971995657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9476862767346463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5396773481412998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.786496317490526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5180809727302353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9713117342012985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7846434457649054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33854947581266015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9144895412979652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15876018516295587, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.618620176501061, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6639652237946052, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9484839409506844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7436730602224828, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.08560540579115283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.821379378436059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7193788510578092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7775015394627496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.221184705441706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.847844223381006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08254280607037567, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7813229576494041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3920792199731593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41839094566917345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28858096941131506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5498111496393936, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6950132057643141, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5480256841195497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.42959958119412445, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5245582175020616, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13858992504188228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47237473379066874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2631249375124669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6582104498336894, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.2993687772671294, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2957478186079425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.158959183561997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.993400652347965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8843102646396579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05595951791835296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1856096116442736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8753846596165538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8486206688820617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6680320860707769, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.955234610459633, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09877900749790869, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8018796681199825, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08865125379453764, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11647018473020254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2505672575257547, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12252505334197461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.589869377475094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47548021945995145, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19673272224526528, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.06414802428329258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07659974683730653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3912625085428951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20459227170412975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3765681621947008, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26556005293228946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9940773243279639, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7568411072132355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21773859745474833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.55256720269858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5479951933584315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40931155600870195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23455377141938483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5122616995550044, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.00024184842981345156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35443352627960856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8481564555078454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7249712103361776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4968298954319861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39684964809848755, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.22355121518277854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9244025149803101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137876500903217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9814492694945234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28673815699698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48149419908692503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17993939239804502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06683277865344617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7391974204678542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5780844552818678, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6482773019961545, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7194113849871326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019066561559969664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49724870836857726, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6568027787146717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.13364890723873635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7535444269161173, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.758950484224657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7785410056335325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3524754234098062, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.14270200093276264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7460988978829473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2922481563424022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.168308035592996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17126767666284737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20475324626570157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019490050866260766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12808601673751197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.738681011424476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11320685010006071, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09809962080229662, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.01940141796792494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8262033794160895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7068876374957849, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.35544554994636135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6833181136777711, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05249569574516921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7991546434842154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2654793644128419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8156557552986345, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.33364315949383827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0682109694000741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.418339058140734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7285070050319504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.01468010127078645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11727999887770402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.67847645241692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5680949285305898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8106488467788671, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2595056137175433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6414415135188305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36826340286570036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5032384200292532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07221637744322895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8383905030277208, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11264935092433448, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.504346743450877, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36371677616168463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12253791577003592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.046352985356698406, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.13748909555780053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7801573593539075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3741651193147404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06458955624863671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9785689777035009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0649786933628882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4910484192139897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7656086201124281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5942866770844155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5023531796118237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07096380180664075, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8886731752523527, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14496405361021614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.236668526198746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9165950493286268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.632387921160287, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4404406587623073, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03316734878372474, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.019141006726126397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23502529256392668, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4480666676663323, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3050904910237293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03646022278579486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8380596203919666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.025099754037580135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5553093957249382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9577964080201236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7623315701266766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3560020468948908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7270602653647988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5258536963620903, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3676012851025814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1749991220318452, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3995130432903431, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9164991367280466, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9423537019087269, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9925133877645538, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6347539441022059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7167660081152731, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3907518093901958, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7083855208214416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7325099853886563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5165902927316863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27153179485193335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17442468219327534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5900016378839221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9057224135243298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3078553946396132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4403911934703568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3910216873464052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45412862604766513, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22942664597800655, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6848068564370167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8880357625881179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2299196015133671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.028322500407055085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3343871766381161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6318817454912797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1264004129099452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11911653005094136, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9590463677435088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21009761379127023, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9622778530866023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8955840159463277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.688139978981992, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43948583761525106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6729574900155115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7242974253792693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43971556943260137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2865374200722566, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20436624144043858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8053839911764802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8871154965241403, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8278109466012837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44085268816264467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3001922559569097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19050057959889322, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5186592672281045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6231666715660173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11576384907607973, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7247198012825649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6634649048686205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04926131979946269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06098977000169015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7732710431733447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4750429364098321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34132505763535614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3963094726362575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7044162383297556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44100242266455725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6391664128547225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5263638655770082, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5854459315492493, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5804019260976567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6747028442140484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03387922838293167, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4332156301540717, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0993516081793937, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02033412343957708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8276086812629966, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5546349026321511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9144942412560912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6435983907260467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9602506385780178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4391005621090738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3852232411235472, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5230731366975918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8245428512855293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9404092285305636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9327630691327566, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14618433678672726, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09775853975698223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8180725203054486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5350644172786692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4813165115407647, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8866687831678681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3236483672321544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47800810076522593, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12278078533888159, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6163668228655648, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7296337017469408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.838807523202832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8312803508603577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39261537391073875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5586286131021483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17345148041777025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12792443929452513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7380464291230862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4553761724495087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44003545524259113, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9000948388614074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6993230661342758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0862041093673156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8859065918160545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4186495080659962, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9250216784614633, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06535677895983616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22492811940468216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24283242905374403, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38740247292447316, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8616697813821865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10534148868448523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2088002332543475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8142758754448527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9409265558725981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6487698890088631, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06499568041409698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7352025541834526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19362314560812055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9966475770661367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4252817684921224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23808932312010533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5659647185578713, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3325556912940435, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5623619299267844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03413778227602071, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4609896825889488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45003314097338243, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4986801932994849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5685276583589496, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9102739027842619, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48663856213729395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8239381154509331, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42791220288258836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9882719123529475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5672888627419197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3874948959324902, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9593574740680495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6059719790970461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0738130137619688, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0775320737358336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16735851737132723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04346310064602266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3271518177070629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.015645350389043466, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.377362028150094, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734294825543875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.789077946989581, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6062844095439712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5838969728022261, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7519777993335777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08682554917587648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36232195508663523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6320322586652516, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21620592264351224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6684969570955899, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20280264071458087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7217790909391337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9655476605471007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.034511715381635444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10851145555608976, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5998198417568195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5568285844366836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19351189524132262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3299733859784453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8928157377656318, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03541265079344491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6998694043949554, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8819245753661, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2391152269134842, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.07302311927436977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7744958889459765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.655389362905733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.786253142607036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36694990365722013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18346521665543225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3340046734109212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1111714671270263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6278881117664856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9246953585499766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9114968418311014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.958018149229132, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5351437857483439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3185627352813274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8847141705829247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6979714459662134, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10055970692363658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6408591083037869, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7209661981636297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06827764580262574, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9899135051191474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5992086791875106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7867025251021831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1205167005473955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05612174946547355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5337287677054312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.036921922273258856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09724368948658868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.396158542710906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7351690496314656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7145143920685122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4609535410069274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3926758776746666, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.48643145102562, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8926476800011045, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9467441887676291, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21635962260903052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4838593264561819, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7940800605701839, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7059031413294032, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.12132594225645388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9501664922339164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9677683606215655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6789873459889733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.383082142255162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7759506266993843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9658263995130039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03982073295071453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6369915953404375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9501483822417334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9452601840748942, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2098359400994505, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14791747694157564, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6102232025586836, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7655231037652137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7676292431279672, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7919105768681118, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4442227920019488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3446383869819165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1136639524317462, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8247956341903739, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15770180896284103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4538495840275909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7784293700878016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14570195972705546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7614771857160121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9467293936626517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.440386583821716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30910216411627434, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4095002701512367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9527820876675444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24290447455552888, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7734696742320217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15933538528456692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.02665657747370065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8559001505561741, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5866582800333766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2145077578184411, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6966073052875001, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.007172225876414862, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9871875369464376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7497804256753589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8018222383331735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04571935185944809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06367268031064754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7138323766854195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43573655810268996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38103709185439727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08800212226699333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19770834683335559, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9066315091195651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9860960136180315, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7057525818467072, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4902102246519062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5097995692527384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4609239382328436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7520901773805377, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21706422876150833, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.38395010151281284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25890614347054886, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6833791399386957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3735381522234733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5434068729197514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.817989251802403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5670935337183711, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7593273392784403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3822727355057538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2890994903877824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9833525120718627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4695751312804377, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6691553342991532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8096503890417477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6245986896735543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2013650842162733, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6246465912655639, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9674263142449897, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2957374294749242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22590089567640947, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4442056045553304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8359608746316185, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7095234693897263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9952852940567047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8264837410120593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6398536296432606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5536273174340933, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41344575294309216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5988887067787543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6733097899078919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6653871818205852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.636324807823418, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28605787639470925, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7282986919939889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9145872968142981, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6348205952509556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2188398875744353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.014657839133324302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04684056856194707, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.562822454860239, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34150848943966583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16916640590884202, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7192679199789602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8020236260154636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5959247510345085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6411530180007587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7865234004755373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2285283213406506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44420104915458025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4421017755389447, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9450902075022543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19313674390660251, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24880756059875964, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5809152507917992, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7345223061251949, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6144479230168769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2768262695629857, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20054890106897783, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9322049939548502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23972288566743427, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9844960999084758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7351041709900159, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.09309964756615496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35470368444266187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.688805426115233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42721377395132243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29249976789319554, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.568466203399731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6801546405405392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14131979867806632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7662723923365993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4258535481709753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08391450275906753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10131673304546784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3620194591154977, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0048095023542849, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48662128060929444, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8933245957906417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23246048583737555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02825769905343689, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4229755286655501, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9635550244660054, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7848543183351653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9856345733745717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5811789198316706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7058032869587794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19426783070597686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16510656202209373, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1647515604424381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44957318898813226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4989070636050952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27590549194862324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.014899709129111205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25251351543511147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9387844178993083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16888717054287827, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6227255058207195, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2628201139367945, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3173234295951157, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11317560928117554, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5998271401869344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15098915839810645, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3442339790336433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7991969569113135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2788109085923032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04913121464826564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.573388788757365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4009358586888039, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3919847247483381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9692783845414878, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5110300234828298, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9868570729938746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.153372891443319, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45089754820839456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08107052354049826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34185394683931336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.96879427648971, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2501089934624319, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17093504379509739, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7234882841354493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6374001810979244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4025833915324655, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4956255480105256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32897936421520235, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1802144485994599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1888014275797809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3011308244647031, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14681146377490606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7423328111030065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5262281948865732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21362892206649264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8729387548024932, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.584858221257234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6795592816242104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8097192304229721, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7151382124311587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0794015535751591, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40279324551493567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6187778530283825, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31794302771241223, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 8.479102596936627e-05, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2740362353819541, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9434891134288628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5203336757357173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8157918926767993, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9118313308573487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5623880651609401, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23335675882918672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36366824240186735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37553824672201963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4643221337548149, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8473135140970911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17788251027712487, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15343614524578242, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5355416225276295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6151375104975247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.35545919938405324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38557022312760814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8526870276989209, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3204187431687744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7409604680314488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8318654913399861, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.03223411554818689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.925591151453097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26217960744172286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.014239693097778838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7512844918495079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7926263852241235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5000578590782356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8107361229426637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7026387576194366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21878338367111927, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.058210739590912164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.883022182437931, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7192799135363985, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8846886738492834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.40769850420073017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6836330481068882, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6450230942526964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3160995708771206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31936566436158653, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5542079091419307, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6212173432475212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5288107296717184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11480568659108759, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9232601404109984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4963027745848063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8645044722798543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3511310558827627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8819195866316907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23880243020600145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8269963706157102, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.599533276256305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5982423892239901, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0063552599481875305, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5762719638890839, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.46511579317444873, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20739210397628716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5932824849226244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5092017493735161, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3873588830253425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9802407745825072, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9666582537713009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3132070308193675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5299592212411695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.852460844316068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30879761825758223, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5673319755063813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26422760450616734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13279905242446177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06838858473464215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3603385316033372, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8574570907576948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7891516919717494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5072866816101613, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5020087804762059, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6843497213709935, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7050868208449617, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8399655676733486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.018136480451999226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7662109272692046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6008506321478586, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.37061366421469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13416241181738653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.55688483591039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21062426729847972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47535497772294066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8711435568611847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6007688773066973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33660513295473327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8039594237473078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9745382455496134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8994691263764045, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6009937136199504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23523755103858202, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4196763476736389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16518348102616964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07436826553746356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5687449841461416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03299049892229866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27379933056201056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4538242249445581, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.12475273176693702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8894850823735041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3584616474032114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.984199292471664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8287553478753067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.796683408569755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5547401356333046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8987461179424969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33755872872219284, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3135376683002631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4568810667541747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43354255178099144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7407558066393314, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.06972188867411067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1936612387538974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3792972891052302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4667063361108321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.022354635764866737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8190166316665022, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.48077618449248116, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.03642701244952273, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46298608296903243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.044005927408952816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4822966229184662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8112367661328022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8874801068164193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9638311190524687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5114187916978108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7373583970477322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6758665271453161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9059890800243791, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5219258464072332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34871355813139715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9912019021277296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48135789156548503, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.79198653025855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.01336754557438069, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9041294594410703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4095090271740871, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08428452080662452, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7485462508541931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7491874809604404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39815304737123314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29165414488970454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22424526287536262, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.959636799785655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22150915137081206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.492299069006618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4295330815019911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9167605254762707, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.547418310995514, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.25252121143070894, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8805431870006939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.467672222304671, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7964971459403736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7498862003927256, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6714533282701289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.012713013874140033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1747993173045026, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4411070948122664, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.12578891158504568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0015309580018119107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.374278794412229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6472027684760044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9064127878826684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42470115921858675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8307891394818774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5169722286309717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3220020703351152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2180653544682316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5131776698662482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2084903858024183, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16180168002801398, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21492681898836197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.801887849656495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7765931475916033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5671645798351346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9469859059833854, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9740912659856966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6987663088862579, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.16806762333994252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10411215424111586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.729313955178365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9343641859208196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02380344122233513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06886894122223497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7170168704103566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6470025757948923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02267881039271269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6802415089051266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5619040522926777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20946365551380675, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03866186567933716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4555114764468411, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3730870204519692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9369641824618917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4041976160584193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9710442768200758, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9672240507346184, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6451198435502146, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.16987651865561526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6579805508754168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7382567479729798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47151409041219816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6891595664440346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4003590647429631, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.418386387940195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8619258717719094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9060319473510474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9920942609809278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.601367413891011, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19706342119071207, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7156789981636693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7942687656888885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6625842220589522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7432018216863205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.37642785589058914, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6694042376140676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7590431948205578, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7677679778373177, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6457177549338258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9460596233435903, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12512543568169554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23524963530742116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04313934553649856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8936509955342158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6409196678560336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7207766238268798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.009696583683360238, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7074225922619477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9774284675927645, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9253481707501692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9718297862397185, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6699781883708078, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.40993034483723334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3887343857196177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.28324862272810725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.696129910552272, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4029703899381232, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.44661622926887357, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6220523740884782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14604679669027099, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8865243733437982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3049964059986334, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6606769450800163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08732604600123861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1301073370373631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9289711809707333, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18347342789153576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5447190500086712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06446374898123786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.721301821084348, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.686633967109449, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.42865633649509016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8713041127908678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3836087516053108, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2513451048312467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6220407542014523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02467476015942327, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14115955861867158, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8632954293816655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5815375047072233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9307934073323723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07404182739968168, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.059337081912770984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5034227564180824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.269569976072066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07877604583692777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21860506609788888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7068844309527345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09486848259899006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5374620403611139, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 8.738302484645466e-05, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8378790459574526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9424414765481273, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5683390577129137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9385510866041715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.858284144915191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5230573425341585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16472835535876307, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.49157391957688623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6114397134772285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3787313266939485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6284361640771392, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6020622114374501, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7577821112425138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34549448026665375, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3044769140480379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3034735536511559, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7229734941613484, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.30461353409864556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10424564209211096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8811409820970926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4433147716785586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3695385072538564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6934959279168782, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7462718069742811, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7735626584006599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9734733498562376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6277698686921052, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.40795176620610296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6877454579217415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23591247864993892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6575740985287202, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5365189493682132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3866386491973608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44788837703807105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4531700338396234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30043255557813486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0663035950088795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.660161131790419, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20976183102742785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9975076415059225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.728681491848056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7094712146127897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9263581634560758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.004002511776968198, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7219687199167399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5763523253147735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3033166283266082, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.03436774805397813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.401964531201392, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6879348668393541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6482726962013654, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6841772983927394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10983936989568721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34580202867670584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7645705705975343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37143790289373957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9591356662209571, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11002348171209486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9884115922785068, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18949858549453436, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.42601923852956425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8793839936121581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4391025939209203, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9997375428608277, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6826924748255516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6438328439920074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9905329041763131, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3584747957372907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2976167731338131, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6085203601369065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.831936188345952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06334583712456965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9970577005747212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6987356757722807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9776043545636228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38958257509118055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9429248116603006, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27974132826623266, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8202335629271365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09961160384438839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4864433212173609, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7768131572633341, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7313339871913469, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09879066249533608, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9632912459953298, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5292321335839847, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12815563804474084, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.2416599667759869, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6574602201902389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6286827563402038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06635123203161308, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8417346451331658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49919477007533675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4411653840186469, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4484186755735484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2151559954659945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6950697951408409, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.147734944062746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9926830919641798, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.476418248331268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3281246895247725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8361526018298202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7527542366489242, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3455491437312004, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46331562797685, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5351183560997674, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7499960770355782, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8249290633044182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8430391133057744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9530290017653609, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.325722595879683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8352380534294235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36100950013785704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7211709836496196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20576442200417966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2095466893060971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03014738897420366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06996640118173758, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7801616787507757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.511806603465623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.30020818473177613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17133453278202482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12770004290681003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6233283885696603, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8421792353631226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5260844860200096, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.175268340702742, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.32624083844181806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15606274819214927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10358436450881126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.041952523100282635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6283095215193226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4822927666948962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9579371230464679, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4553597184562206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23475221047471662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14428047476372519, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.633771040356297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7018886873024319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2774056800844322, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3866285194206418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10356075226799044, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.68859885656427, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21115599419319464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6713599759424502, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.38270541236753575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2722367712868048, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7489192149445898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05181211703298905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43796948469136754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16486012818358975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2534654677998762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22684828028923798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13537935165646675, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2532850320054032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24506138023791557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23071072343816956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8997109341665939, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5697075963168912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7145878649134676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7547673206631029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7034926131554862, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4313297064719539, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7214143289829371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9757522433374517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7102077768375454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4687320958056558, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6986570263243543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.41180199063819667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6186463600923102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6855731164856556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05783456562751166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2710760167789559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16406818487423092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7181284999471278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20368852113931135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6093725130542103, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9571876982817717, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4953836827475899, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8959756618541546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26490094655900576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07033950757051066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8451304240052759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5380833618316561, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20986007389356875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7168437420829141, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.908178958038905, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8417977054009604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6261497019828826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5863303594182641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7990019246702322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9244244244578519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9369782585061828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3819988926019824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31479285327769135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27556390979055023, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6731996081172018, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4789987791356296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5734589315833902, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6466091467229824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.141396059290686, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6303426713519511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7281661413084648, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1690301318648857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45644483500269417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8337231193921206, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03784996203127999, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9249407690242868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5033436616065616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5718361520194986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.015431410461588024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.293760398128621, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37303290630995445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4858296977401009, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4267595941143514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37896372571917114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4722720115429948, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6627230914492321, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5519334220705585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6555537055013865, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7469245704611125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.554531967251501, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6037949916647338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7143430064789955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18293920279715903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8052027830901798, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41613451426408954, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9849438357443554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.034273923317056365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2643887133742375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27598348646136817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21618475294766148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20791855010849458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609131299125165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04642137352398068, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7767098990013992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23272966307491916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19758952887918602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.823849151161913, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10369388673710067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10448844288226145, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.01906728457858442, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21851013430029442, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10462986194060697, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5286828818117386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7782665891840455, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7676871691042497, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.08219076520296098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46230339424847444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32096163059609895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38020334548079315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4024372900421618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10466810473404653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8252012228141101, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8036483265062169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8871164432406864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.579159021387633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33887265832573354, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9909747003226808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2752879500197547, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6607243061997619, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9264664949539461, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11016865899901451, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5001112261625855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9822707543264684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7679442726448122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.776639220556558, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.23574780285877672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25064715185436226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.868103590429973, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42043959868854563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12712810946820507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8131642296042871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9851523240897297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8248469591104584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6921868344383266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4635456232157089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2653912373974381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8725280190906328, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1438187146321912, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19205855456165022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0626036947534363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5197096417625544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8593148403607012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3599417383549346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7352410484846905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2164019263188326, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8381420462453004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4907701378837732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8860746151006562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8803021281227978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7906124689136316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.00263391550043246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4705459256017306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13722096616037227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6701566719153655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8845269734294747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1804431817266785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5818945099353301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.339528013254657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5129649163477632, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8142276383816858, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23003461244157575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.885267196436422, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07594570969839642, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15944691760632068, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08211476302184173, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.24966201556193623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8482454447925432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04979628170603467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8425050835755912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9656908809403595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2521611283998073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47520252185836576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41073529721220337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9029234716035257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5768355075400968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12602634102050803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7507458999850367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8986059952702599, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2849504467682973, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3908794832488258, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07731175695314452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11926405020919773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6782482768019895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9033951059247851, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.42434847191535896, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.003612122505643578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6094694932194633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5207616546668403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9631823717363901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8462512460732008, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21236973105702206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45538543955253563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6680818018179187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34382484053405804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7926146866156889, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.907116701647517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9347520710317525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7708720065553918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1519931034420281, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.912054124081281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43722718249583314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3903380609229159, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8838935373368211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.85841308780641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11248751973864302, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.2836655310365892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4266273769729807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03822744861355187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08962807662313499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9398586701498235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22966876132151404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7224562769310678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26022342248713426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7817249738896195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7637920002718273, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3107316758095118, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3699170749570828, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.859229256379735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41866657820585274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2992571139730553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7078386673730579, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.407128579482845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9281826109685725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5635763990672553, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5597720382893598, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.08066130000882321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.787994050243797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7108231838425472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45461216368602275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.679741416377696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9643791635270467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7942627526794668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04324694694034914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7091825701778276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7097333454966437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10901618217050713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8169369998189244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9260621888945166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18234536323405437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9005085435059081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2983450758083874, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9241343838816103, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.046046258705229715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5585542070795888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43400752756601113, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7958449308935827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3904707021942426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.020354341601592996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8485356396741857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.060416208602430466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6543784478026247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5694597045961687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2850418120501599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6291707628223366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.004158675200426343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.432120752276401, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9142772957448417, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7776722621001213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7749009748395179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7100677787033487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4047591690303547, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8122562704333733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2952496291924738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4077995551986766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7522532509955073, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4032021323729291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5443622024584194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9081854943312777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7453475389137505, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8971737413805785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5797170734518702, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6482287023965914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07341939107573858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6528075606926507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6920664816052255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2932101536514151, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9813327194805652, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5047748608107911, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11584062483274904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6468246718404131, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7209358752600905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6246238382233558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7821251648827034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6887721938729752, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8177865385117984, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8154446408552494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6890906516282014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37306005093242467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4913209660176239, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2317345588980968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7291339343901966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3428633459972694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03872717582393581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5524296023732147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7466215048933602, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.35593792418554693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11921837971937488, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17991733507025431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6389207522784712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5826348417220832, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.995935688089423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1442331047667209, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16147171947625383, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8617158250663821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20346577097983176, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8783685447972371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15673387891183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.056754476665147546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30614554189056875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.024292888683593805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0547899960799223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1262665524181925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167857656457737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.743891354979417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3404045118147663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11144117944381882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27832796832233897, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5727414751068269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44845612943262436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7301914864824215, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5629661233590271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5171664412851469, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6393883512855782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.651390391273925, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12979581697257747, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.15561421406725073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7880065906526621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5611763837232964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9879425186055573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48594313349584595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6081422848348228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8324838087087301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8959335912305455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5194439539661742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5206693005399086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9553494925384571, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5723280400810036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5449313536604785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8979192204601083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5109526601866405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9408426252072966, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27471429839567474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9998288864449167, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46974974732728114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7725659998161718, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.643433426545498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9428775580761821, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5512536164404886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6510489620413944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8849460195448537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5701261426649562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14253590841847696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7391110330793562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9390936678198674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1509367860555213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15737520078766032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9290918338360674, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49512743714220186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9441932445701156, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1640064254372946, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5646453281972832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5257118118005686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.889116889844497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18687014459518725, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7710026208972844, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7230683101820701, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49794923995474827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9753704193436554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.358128181172259, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9837300167850673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42871551140502406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8035834699960005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1593310760922273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13862805471514172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4900022806653883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7385267125450217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7351102568107137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28378067045048594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4310176149906779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6175418672755904, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1253783922870979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3511219862550856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.038077943795882474, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.522914240812792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8897066054038816, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6293912533065869, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10915084023168298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7634350250774962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2152358725705652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37887765377290394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.663040025473981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8447685863989982, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5629206459741789, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07057889039147636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9281412530087263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20818618156145519, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39031574094165866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7625538287179734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8448549316834468, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6707425677543148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.513732167594162, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19154560784725283, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3933251783373988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9229953019381019, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.747604075528572, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8790881143270841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2949017609538882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47725868751577916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.801935265458364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39876912563318867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7330205110125845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23553258278065425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8243812819795904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6003910709161302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4000230392096369, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1261768378081598, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5476476311558078, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7369341182388389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15700085291894128, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8435229189628299, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.810229841095194, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5421634543364455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5648382395291391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6159421377247025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5830837392979384, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.06473022343943247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39368753226183273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9199371268280587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7384609348068976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6319892053423437, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18644868562843553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44912289766405844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5621972392202941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7045130158496165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8667228172819756, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.02453308088177919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6788747069938541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14967223452142964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11434272331206619, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16056910663678692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3371397098836937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3215714407317374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1437242388999882, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3008035359514538, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6813560268746612, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 0
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10011, 10012, 10013, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10080, 10082, 10084, 10085, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10096, 10097, 10098, 10099]
    representative:
      id: 9938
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
        - {innovation: 0, source: 0, target: 5, weight: -0.3202138980255642, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6163407688374587, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.22845596768404408, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.22629695194140909, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8188326404826765, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.09895514888049384, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.15051617213813961, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.830072347790924, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.39974824014519683, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8174509528924314, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.782739267809194, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.34273426448105715, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.020680780723734804, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5720642622802463, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.02165254518668358, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5599857237639532, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5800678580054901, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.32672504996752316, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.1467236901366007, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.3340717314785411, enabled: true}
  - id: 1
    best_fitness: 5.375054784696004
    last_improved: 98
    created: 0
    members: [10079, 10081, 10094]
    representative:
      id: 9943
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
        - {innovation: 0, source: 0, target: 5, weight: -0.40944420937789383, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9712197509980889, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7684632729890828, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3999855142383164, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.19863493912015096, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3527812651916875, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.29615354959756335, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3685749458938954, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.41548745751230287, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.904777504490172, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8935455264378167, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.12110473940330468, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8620750416489613, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.2527344083214502, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.25102248716756126, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8516454403914779, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6622816910852665, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3803805937025533, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8555016847193231, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6851896496471341, enabled: true}
  - id: 68
    best_fitness: 0.00600744398602447
    last_improved: 95
    created: 94
    members: [10010, 10015, 10086, 10095]
    representative:
      id: 9909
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
        - {innovation: 0, source: 0, target: 5, weight: -0.3942912981380009, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9162592179993534, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6578551007188003, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.41613711860421265, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.02872976491697643, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5571729770992269, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.1434245601876749, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5036235858014195, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8797565641547971, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6673888290207464, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.20418236068085793, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9930851323819574, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9797606105546595, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9514678386183104, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5465451044541125, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.1750228762630135, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.16468358254172188, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3857833433403215, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4812793133327766, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4289433293422791, enabled: true}
  - id: 72
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10014]
    representative:
      id: 10014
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
        - {innovation: 0, source: 0, target: 5, weight: -0.9045037244749476, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8110087806410624, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5590672639244156, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.759167393473098, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.49736185630565166, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7083038718865273, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2710735864321012, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9401147784527413, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4531267620239159, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.866152712083623, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.596370298302145, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6406535195657364, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6488794264642239, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.015497457593930841, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.13154911807047442, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7530417399935143, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9116102109105408, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3268551272681288, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.21782577101010148, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9968037237374958, enabled: true}
  - id: 73
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10083]
    representative:
      id: 10083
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
        - {innovation: 0, source: 0, target: 5, weight: -0.08219076520296098, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.46230339424847444, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.32096163059609895, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.38020334548079315, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.4024372900421618, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.10466810473404653, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8252012228141101, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8036483265062169, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8871164432406864, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.579159021387633, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.33887265832573354, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9909747003226808, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2752879500197547, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6607243061997619, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9264664949539461, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.11016865899901451, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5001112261625855, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9822707543264684, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7679442726448122, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.776639220556558, enabled: true}
champion:
  fitness: 10
  generation: 0
  genome:
    id: 77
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
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9163317872871195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16529714022441633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
history:
  - [0, 10, 0.10050888116446305, 0.9949479510276236, 0, 77, 4, 6, 20, 0]
  - [1, 3.7531109885136473, 0.03753124610706491, 0.37342981467381986, 0, 172, 6, 6, 20, 0]
  - [2, 0.36901760170222564, 0.006087830345348246, 0.04341263347663076, 0, 231, 5, 6, 20, 0]
  - [3, 2.5024157357421384, 0.027841413857085825, 0.24947403866805076, 0, 329, 5, 6, 20, 0]
  - [4, 0.4957040124454251, 0.005427793747139804, 0.04947561140063824, 0, 407, 5, 6, 20, 0]
  - [5, 1.789683939818985, 0.02615525520204114, 0.19174599551387492, 0, 568, 4, 6, 20, 0]
  - [6, 0.8709192605842848, 0.00909469263258309, 0.0866746497071664, 0, 699, 5, 6, 20, 0]
  - [7, 0.14646949876497617, 0.0016179678979903892, 0.014605837901943489, 0, 712, 4, 6, 20, 0]
  - [8, 0.3943658956390412, 0.004058428416721549, 0.03924344358848883, 0, 862, 3, 6, 20, 0]
  - [9, 0.24174835838243122, 0.0026491513755688106, 0.024104788702100866, 0, 908, 3, 6, 20, 0]
  - [10, 2.8514416932203073, 0.02948878899353772, 0.2836672042199151, 0, 1010, 4, 6, 20, 0]
  - [11, 1.2775983947290604e-05, 1.2817558508312959e-07, 1.2711567795230672e-06, 0, 1124, 4, 6, 20, 0]
  - [12, 0.026056543464141928, 0.0002741848476172944, 0.0025929590720547195, 0, 1285, 6, 6, 20, 0]
  - [13, 0.8067340687283853, 0.008745875065422529, 0.08037753130738917, 0, 1359, 4, 6, 20, 0]
  - [14, 0.19116579054693927, 0.0019429676163712146, 0.019019618447617653, 0, 1436, 5, 6, 20, 0]
  - [15, 0.18031318412390807, 0.0022431834947499014, 0.018373114229206244, 0, 1562, 3, 6, 20, 0]
  - [16, 1.7428296068481686, 0.018377551335721342, 0.17341419217425225, 0, 1671, 4, 6, 20, 0]
  - [17, 0.03986285840975472, 0.0004319597027540641, 0.003967623507756815, 0, 1719, 3, 6, 20, 0]
  - [18, 2.4432119412436633, 0.03346815427900744, 0.25673450461519576, 0, 1850, 4, 6, 20, 0]
  - [19, 2.7793701256407166, 0.04924377889000116, 0.34595157450324515, 0, 1936, 3, 6, 20, 0]
  - [20, 1.2490754327189613, 0.01251765399704514, 0.12427893913200763, 0, 2031, 5, 6, 20, 0]
  - [21, 0.09434166062109582, 0.001134970312743981, 0.009547368946623638, 0, 2146, 6, 6, 20, 0]
  - [22, 0.3488890630516687, 0.005747031437837096, 0.037111982893608425, 0, 2264, 4, 6, 20, 0]
  - [23, 4.004507091591639, 0.06981153836559283, 0.4612655303303824, 0, 2316, 6, 6, 20, 0]
  - [24, 0.6292263206336141, 0.010887712913817613, 0.07654793130117389, 0, 2426, 5, 6, 20, 0]
  - [25, 2.910073707125732, 0.029330018713646697, 0.28953172142820194, 0, 2501, 5, 6, 20, 0]
  - [26, 0.397465090059748, 0.004125656287789203, 0.03954738304394559, 0, 2638, 4, 6, 20, 0]
  - [27, 0.045481741230336076, 0.00046588945176867286, 0.004524919750725236, 0, 2769, 4, 6, 20, 0]
  - [28, 0.5410071875811675, 0.005597808572287447, 0.05382372758871645, 0, 2818, 4, 6, 20, 0]
  - [29, 0.1787459754732235, 0.0024507246565132032, 0.018252159325610067, 0, 2978, 5, 6, 20, 0]
  - [30, 0.42848980683585236, 0.009483790460324156, 0.05486346233461446, 0, 3021, 5, 6, 20, 0]
  - [31, 0.2366195373834247, 0.0039699732548383725, 0.02722925232261857, 0, 3195, 4, 6, 20, 0]
  - [32, 0.0026777287201609676, 9.280119302741857e-05, 0.0003952709197622467, 0, 3232, 5, 6, 20, 0]
  - [33, 3.3803797713843773, 0.033967097621656166, 0.3363289324474645, 0, 3380, 3, 6, 20, 0]
  - [34, 1.760093946284902, 0.02774442416771055, 0.1880698719781749, 0, 3445, 4, 6, 20, 0]
  - [35, 0.05429172648355527, 0.0010543541547398195, 0.006845143722593014, 0, 3577, 5, 6, 20, 0]
  - [36, 0.1899002555191868, 0.001926366237658264, 0.018893524066529194, 0, 3608, 6, 6, 20, 0]
  - [37, 0.7758030064628764, 0.007797704252889861, 0.07718834617562985, 0, 3705, 3, 6, 20, 0]
  - [38, 0.0006071957818527306, 1.5489475430197456e-05, 7.984656396077994e-05, 0, 3899, 5, 6, 20, 0]
  - [39, 0.0021099555957281367, 3.9466334045457146e-05, 0.00027126208928749735, 0, 3984, 4, 6, 20, 0]
  - [40, 0.5736938317570607, 0.00731993109804762, 0.05847382527125696, 0, 4024, 4, 6, 20, 0]
  - [41, 0.26867619461149517, 0.002845780347987833, 0.02674215588472986, 0, 4101, 4, 6, 20, 0]
  - [42, 0.23667099212196346, 0.005218291331725617, 0.030618197316625802, 0, 4296, 4, 6, 20, 0]
  - [43, 1.9481739250192256, 0.031495486164556274, 0.21295058057523947, 0, 4370, 5, 6, 20, 0]
  - [44, 1.7349566477009337, 0.026050958670532417, 0.18302726823781948, 0, 4410, 5, 6, 20, 0]
  - [45, 4.731538214136887, 0.04756844711849069, 0.4707590422886881, 0, 4528, 4, 6, 20, 0]
  - [46, 0.04699903241767138, 0.0004785245538275491, 0.004676130239209823, 0, 4631, 4, 6, 20, 0]
  - [47, 2.2139711040122605, 0.022808526441857695, 0.2202662672674984, 0, 4796, 5, 6, 20, 0]
  - [48, 0.046999031405676274, 0.0005693425112019451, 0.004713626939939544, 0, 4820, 3, 6, 20, 0]
  - [49, 1.1458838212746867, 0.013499665285350505, 0.11512159961511374, 0, 4914, 3, 6, 20, 0]
  - [50, 0.5688209341697871, 0.005957770769613175, 0.056630756345064016, 0, 5030, 4, 6, 20, 0]
  - [51, 0.018532292449413915, 0.0002819500532569554, 0.0020704256190548624, 0, 5111, 5, 6, 20, 0]
  - [52, 2.600872074895422, 0.04575037388958513, 0.3003411607098512, 0, 5204, 2, 6, 20, 0]
  - [53, 1.6384413194464424, 0.025952010753333834, 0.18349677139642387, 0, 5303, 4, 6, 20, 0]
  - [54, 1.9321342387845124, 0.0377057478278799, 0.23446462053259157, 0, 5441, 5, 6, 20, 0]
  - [55, 1.0201958987232247, 0.012702820955650285, 0.10415609505417277, 0, 5543, 6, 6, 20, 0]
  - [56, 5.290279805288776, 0.05525335320986209, 0.5265709731070993, 0, 5693, 5, 6, 20, 0]
  - [57, 0.27145863207883225, 0.003324028424205745, 0.027434715452747838, 0, 5778, 5, 6, 20, 0]
  - [58, 3.381194735493287, 0.044379983749729686, 0.34990290980970895, 0, 5887, 4, 6, 20, 0]
  - [59, 1.2799165854823256, 0.02859162679740963, 0.16736504939680338, 0, 5956, 3, 6, 20, 0]
  - [60, 1.0016186108579657, 0.011348648590299538, 0.10020716832213034, 0, 6013, 4, 6, 20, 0]
  - [61, 6.098992199817014, 0.061160428734672354, 0.6068258796265089, 0, 6143, 4, 6, 20, 0]
  - [62, 4.9918387791602115, 0.11193410837955171, 0.6776697982308444, 0, 6293, 5, 6, 20, 0]
  - [63, 0.9660704787831784, 0.01972037175948642, 0.11475456100522638, 0, 6303, 4, 6, 20, 0]
  - [64, 7.081158270943442, 0.08926692417851276, 0.7127155044413371, 0, 6432, 3, 6, 20, 0]
  - [65, 5.733084442097857, 0.05741420954783804, 0.570426882919446, 0, 6531, 5, 6, 20, 0]
  - [66, 0.8738254698186438, 0.020951814916919616, 0.12263589742121553, 0, 6635, 4, 6, 20, 0]
  - [67, 0.18842729443284842, 0.00207175648122485, 0.018796384463800775, 0, 6711, 4, 6, 20, 0]
  - [68, 0.7410813212701596, 0.012305971756137115, 0.08794266173589776, 0, 6883, 4, 6, 20, 0]
  - [69, 2.3079374849095906, 0.023633578995475225, 0.22964738683437264, 0, 6989, 5, 6, 20, 0]
  - [70, 0.2783646876615447, 0.002796422992917546, 0.027695793824640106, 0, 7088, 3, 6, 20, 0]
  - [71, 1.3004297815588362, 0.01661512144994208, 0.13227798697260232, 0, 7178, 4, 6, 20, 0]
  - [72, 1.016157737823111, 0.022101726151369485, 0.13529568067503275, 0, 7286, 5, 6, 20, 0]
  - [73, 0.46705298869501277, 0.005876494212076455, 0.04759145971486073, 0, 7348, 4, 6, 20, 0]
  - [74, 0.31558380404956565, 0.00336014343878919, 0.03141173477880017, 0, 7489, 5, 6, 20, 0]
  - [75, 0.9660814928045223, 0.013126818367147585, 0.10168121643187067, 0, 7548, 6, 6, 20, 0]
  - [76, 10, 0.10001929690781097, 0.9949855077698992, 0, 7699, 6, 6, 20, 0]
  - [77, 0.22849785677776305, 0.002413877857647614, 0.022735556072976452, 0, 7782, 5, 6, 20, 0]
  - [78, 0.6163253562345216, 0.006218808258954334, 0.06131934130619603, 0, 7840, 5, 6, 20, 0]
  - [79, 0.003762127118144984, 5.102693007825692e-05, 0.00038885517912577597, 0, 7952, 3, 6, 20, 0]
  - [80, 4.457469747777178, 0.05062725665899062, 0.44686783789343365, 0, 8056, 5, 6, 20, 0]
  - [81, 0.469903688666817, 0.006817155075318516, 0.04914715099424908, 0, 8171, 6, 6, 20, 0]
  - [82, 1.0507416765673545, 0.018344579883479827, 0.11946698321449724, 0, 8201, 3, 6, 20, 0]
  - [83, 0.043443305740646664, 0.0005705021480788987, 0.004482031531932801, 0, 8307, 4, 6, 20, 0]
  - [84, 0.05805427806844397, 0.0006557440439406555, 0.00579149042990981, 0, 8431, 5, 6, 20, 0]
  - [85, 4.186828963925469, 0.04879482410600345, 0.42022282965203317, 0, 8522, 6, 6, 20, 0]
  - [86, 1.8249551065757128, 0.019719298576137568, 0.18201729275792622, 0, 8660, 3, 6, 20, 0]
  - [87, 0.022293363583521707, 0.00022393115258096893, 0.00221807250425652, 0, 8728, 5, 6, 20, 0]
  - [88, 1.8392712861444793, 0.01968731496856512, 0.18331016507492126, 0, 8839, 6, 6, 20, 0]
  - [89, 1.8278407435403297, 0.02708365552541508, 0.19607837758429086, 0, 8983, 3, 6, 20, 0]
  - [90, 0.21439304731676678, 0.0021984279415091955, 0.021328426738730748, 0, 9086, 4, 6, 20, 0]
  - [91, 0.21438443205456031, 0.0025194116926085656, 0.021585772183374378, 0, 9160, 5, 6, 20, 0]
  - [92, 0.42891158778229677, 0.0044583760156045055, 0.04268769807444004, 0, 9241, 4, 6, 20, 0]
  - [93, 0.8561634399681399, 0.011529501146245342, 0.0889333298723456, 0, 9393, 2, 6, 20, 0]
  - [94, 0.5845030443488289, 0.009442711118348782, 0.06741916858780105, 0, 9467, 4, 6, 20, 0]
  - [95, 0.21396413027288097, 0.0022164664509613354, 0.021290316186656267, 0, 9547, 5, 6, 20, 0]
  - [96, 0.9660671193922562, 0.01098915338343932, 0.09643608177478752, 0, 9637, 4, 6, 20, 0]
  - [97, 0.0009282670490832095, 1.1772723872411812e-05, 9.380284470600223e-05, 0, 9736, 4, 6, 20, 0]
  - [98, 5.375054784696004, 0.07389838208427904, 0.5522758357538049, 0, 9876, 4, 6, 20, 0]
  - [99, 0.5431117770152087, 0.009348838343415398, 0.06303224661976435, 0, 9970, 4, 6, 20, 0]
# checksum fnv1a64 b417fc082ea4c3df
