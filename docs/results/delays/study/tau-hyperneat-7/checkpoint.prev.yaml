taugait_checkpoint: 1
generation: 30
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

rng: 769496917578276801 16710945831161580126 6123108613018038165 7702396712928611290 8553251907856010238 16183436557534701454 8500493849180067116 4431512022309831943 14995346298733980870 9464234296994228967 8927476181017688067 8407245141199551355 5142130605328640696 1458177667308871648 717486144803118091 13812205203356001959 6314237647286797338 14365458742382325918 17780731273219306532 5893161096246643400 13896657913800191121 11510066136227401730 15575046509234022017 13967691224731885316 16407980644850745059 11691977819699989046 18158299713491694439 14920554593483831005 10605135587428582412 17023925083672002636 15796748591684583551 12340780430518167678 16252309909426901844 4832329960384467090 3227447102628000233 14473906327796805850 10407698855466716531 2292015467856261340 14503122347645623640 11981919159335570722 4993476510545141960 15565935387269210988 16250839527390064946 2947032800947400266 4305818659368142129 8286370791944958360 7398739094600040473 5764507245976067223 5853653450816842260 11274215897885626837 408328667540036125 6562564219568380933 18303429887130240332 9429170582433346059 12157910130188329182 10665429581596846972 15233882787863689233 7029456500294704842 10262197011645676415 10032184535042563254 16113120088189734644 12383480014859286447 9312897537692202794 10155611982282233962 5866945849346612369 2637093690903229707 18114976889585025335 10123440355646019553 15285108001115269212 13339170192448585950 14379967947045036734 6250350233726956124 1701914608864025217 216629459730571514 7503366087173300433 14835080083221534086 3229515103553765833 2883453668248322900 12480753364121017384 2430167556902467015 858150819174441516 12299724744243934790 11683418285689889883 6309904027678638485 4885737568727487724 7148330259850040358 17357211713681283738 5640261656186587762 2100934268294918283 2210774268213929086 15075581235342129138 16047970948896071078 9440411529598808678 12719386248898384511 10705653283228280811 15264508778561596840 18154173591437183945 7472811956578460140 8175723652705402437 5124858067115543716 18042953119500893916 2043650475053600359 2289174433958491742 3166252790752840999 7881106983398417074 11397659163406066945 17756150818404907851 12457627485961459058 11271466343773862734 9865467763078571076 77443705054214354 2858310594747253808 11581838058211357738 11663713255188110183 886672342804995484 9811396452100227330 17044394509562822136 7910484109695221169 16261887288424618631 17777661954138411537 13993353106400443466 2484429573261796883 3894339761119612475 15868408229018506368 9074002931405615533 9730397741261559086 1391040888382585206 5362732356281050996 13460279517254857518 11400386263079574082 4193289481177997856 9736819605579916307 8463297833351426357 13987367931711481128 2089060583829139390 16018787922425505597 6313825036885093264 16882735113455140418 12573270071397214701 4733853037432705545 14889988344929355976 7146888974797190366 3308568091759366417 9274361545616975956 9099848206561032947 11776255202637408637 14228217184192547948 15079267113021556953 14632643212436340568 10290928397012418620 7437132224210510949 15738500930901159873 3336399652804965253 15967187919490589845 3617174632915975188 12082254991021018694 12638183211703408065 33675656937689104 9960236837495864560 3793465348902591738 6015721247515503181 3266979216480594129 9593916551354696097 16705077086421054101 1497773430675200130 9027903462989003201 3227655792065885703 9450508239009444201 15821794817011223456 3696286792749078581 9348567831875064312 12829688770863473245 14110285923478629662 3216152698595086071 1597810133315957264 6163043452025772997 17705716782618229741 14445605225221245532 13566645450529643237 15445473092123064534 10316561774286971869 14455227373080775314 9485393848897070480 9040276331008341069 17750841597525634680 17022432822579079261 10830823797324276425 331555571930409581 8025426224742969667 13633235066779020933 1476196618795052156 3485040416022157254 15666359208436241431 12830540391130879883 6908807087342802022 17579643118049399550 14393095234346507802 7855398348549838226 17564827992061871256 7430115751149613856 5376326368794393636 2113527820348879869 11821280014388704969 11848788199075728720 17069874104209756021 18392647977065537414 16824281917183851861 9195719485757027577 10541439591050592671 6887310316604298229 8686410625509984366 10970361228158830375 10370638312668289631 12440049998796331740 18197933732654603846 1945143440065875854 6515171029728562474 11703433513528036281 16765560361401384093 15068881876043468858 5518519599056835551 6397155313231584791 16990056734566520117 13024532457205522456 16860519564700367524 4706221789905686542 5804824730382156383 6230047353109879245 2236447058356695000 10536119046431437661 18386209529334872115 3953910788861995217 17809577281020244101 7897907832890073895 2682079081540462312 16635469958477192914 9944547033154036196 8024938623189547402 13915707916345140424 1443161359919828705 18094631201728535261 2175295154350424026 10835836126302949410 184585982710245664 2403462335027942648 18258217740680104532 16504887394183510504 5906733130952159240 8173057808489352146 2577752391202503312 11559570484471264902 3556796548230878847 4169927822310798290 9131835157715382306 14857703718199594444 11802475815303890103 8957529423618167185 4662249350049863394 7150041669757814343 2809636956704839797 6639959129552001748 1616579187166646682 2990339116964201031 9752083685137872397 8866110585990636588 7405064299310032416 11129174789737084526 16909601208327971500 9375511165488843023 10938409396330019149 11662644889093919362 14090670125240862029 3165403585181484009 12695399747768612126 14041146751033718182 14080473307825454302 18198260585456598446 5541699025924699632 7889903730439685106 17314931863406549 237210985450102121 6249188770565990472 18291873020584304496 14639125792430550293 5321846153676740706 3627811696247908986 7639428252016704292 8062913656740882936 6363046501746954685 14216231595386764233 5053966467436618914 6863927740089136694 14271027328404852128 7144541530129685211 4117111896796477409 2602507829750290585 1896048780562301398 5549009563239324827 839736452900352589 8236443331089123390 13755825331651131507 13016760063200730432 7509489754806117761 4862458474174278192 13321008236638008582 3302422420773957242 6586476560209903590 622851455556396257 12345806478965033087 14880048025743783837 5306425326380670860 639066140124444751 265
next_genome_id: 3100
next_species_id: 40
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 10, 22], [9, 6, 21], [10, 7, 23], [11, 7, 25]]
  splits: [[1, 7, 11], [4, 6, 9], [4, 7, 10]]
genomes:
  - id: 3000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6282882814628493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2171267119651417, enabled: true}
  - id: 3001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5092491275842508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8911373753048764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6676624513177964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.210678115575494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13828736088023602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.106283214372084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4660194397523155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0142301929815807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02977572898127323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5064332774486895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5185850721273881, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2621077207410316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7096581643147095, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8118688143411421, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0780288282083494, enabled: true}
  - id: 3002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.140918998601275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13375414317870105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6628810426569047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0240415037325565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7770167291595709, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.405089918851147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7757909114434156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5152594521822533, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1075496980015096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1584502463734444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5924977511399492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4657401673731961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8069749206391126, enabled: true}
  - id: 3003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9839302164169561, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7238934383422033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38426673735116745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7565189448812266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6282882814628493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7189337589771357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.48998795463081235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8839929550143375, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2946940349253908, enabled: true}
  - id: 3004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9531363987646253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5971150594840247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4925380340771389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1939848131532975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12075288935561007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2466526753928378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19893055504523127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43456300983530527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6321031886633821, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4006356765396118, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0649799436157625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.019705001827409, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7072137927968158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6715044888632886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8453759510612635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7637887160150236, enabled: true}
  - id: 3005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7238934383422033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4531837912547575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19893055504523127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02188790678936381, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3470105807382008, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25780005849731613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5284119902556106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6715044888632886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4014181237822605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9588468235008341, enabled: true}
  - id: 3006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17516624971191785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6676624513177964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6073224953437923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7770167291595709, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6282882814628493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2309796120735286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2739055249836031, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.043223101420651666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5924977511399492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2517211380908027, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.011867117450016, enabled: true}
  - id: 3007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.42766835338495013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3627411001001546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14375696693815843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6964076431708714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3409102255712986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6991512508391919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6282882814628493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30513671792851904, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12948329992921595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.028840892101873, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8232312650628848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.661112630268513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0804884416757964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9400794250771084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40379296646944396, enabled: true}
  - id: 3008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1211954421745587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186776137627382, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.169944508507578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03357329762647243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.330503410815955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9507504733430474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3890864982723723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2191101131011959, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7419770843795808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9575524865833454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6298050561500903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.375151633264561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40592461078045594, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9361644102090023, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4150323371922666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.227016398514476, enabled: true}
  - id: 3009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5530402336251627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4524551640362372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6628810426569047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09865637255960932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4609897700477137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7770167291595709, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0814265564012577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7667928145927788, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7916918662722889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1584502463734444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3355950340508327, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3558352958260163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.011867117450016, enabled: true}
  - id: 3010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2718448188373994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2607992632494247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4925380340771389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1180286399228574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5527090074361002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19893055504523127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43456300983530527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1824055179267483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7072137927968158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7006460655155894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4014181237822605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5704954121586352, enabled: true}
  - id: 3011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7687248659215004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6019722302508326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4322220453163412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.520875361729042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8732292263761067, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7183138568303722, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9349054921081377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8640372515932166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05462881018481536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6216529047659967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6079517592871038, enabled: true}
  - id: 3012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1917800492816286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40399396113338765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31292505414697175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.210678115575494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03357329762647243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6468445341757858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.240294191557421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0157837982184919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5018130410795143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3113883671044417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.072545755055902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9994799251663844, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2430598267698395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5185850721273881, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.209127499701741, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7096581643147095, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4150323371922666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0131190703959931, enabled: true}
  - id: 3013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1917800492816286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7687248659215004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4179164263307999, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.169944508507578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03357329762647243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.951192645541636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.240294191557421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10493377213642296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6443011876367684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9464338820543453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6298050561500903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.209127499701741, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4150323371922666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.615762874991715, enabled: true}
  - id: 3014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2185882558373091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6676624513177964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16301160718570662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3103813040620143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37515112581810567, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.367758806053058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.369692220982417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2739055249836031, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1584502463734444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27897226882532955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12416563859422088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.027479754482595264, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.008187365055335, enabled: true}
  - id: 3015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4061687539856941, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1608345997001186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6970080896577873, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1449575500878186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9935613195222981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8641828161876159, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.06454929348198857, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4987699575791265, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4014181237822605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5704954121586352, enabled: true}
  - id: 3016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1917800492816286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7687248659215004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31292505414697175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.169944508507578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08902384709697461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5747506072619446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.438960040177876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05498865303991218, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4595242762128206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.492491983870079, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2452131233279606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6298050561500903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.209127499701741, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4150323371922666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17244109815498387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.615762874991715, enabled: true}
  - id: 3017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6676624513177964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6628810426569047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9006616189627101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3103813040620143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7770167291595709, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34184556664748833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42954219479280337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0618970352632275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8699116771614587, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5441958933356141, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3280210693361323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1584502463734444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8632134245526206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010878310200717944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2200487677925786, enabled: true}
  - id: 3018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4279017737403275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7687248659215004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8826857002513528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6073224953437923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21954139388197702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1498450135617917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5151678166777023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.383462325990822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4923378690485535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2431834009315575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2197921371268163, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6740451038672386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.49375218664550774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1521926659278374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7306950128172397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1344966551149733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4150323371922666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5007153463993095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2200487677925786, enabled: true}
  - id: 3019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6610725244252567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.119381325604225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4925380340771389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3827945186327426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48121173595386557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4923378690485535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43456300983530527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1269659948175121, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09912682487683146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1027525281266084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9349054921081377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6715044888632886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3939193812643085, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3465481627455373, enabled: true}
  - id: 3020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9725675278187318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7238934383422033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38426673735116745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03357329762647243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.951192645541636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5529282657535912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9693661510264776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3113883671044417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9464338820543453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6298050561500903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1469044264168118, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.827870446242961, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0490983790573014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.516460157270256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4729267649073446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.615762874991715, enabled: true}
  - id: 3021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6639366453106026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6849061189166472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4985341116006294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4069460118768087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4535444632006009, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34184556664748833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7007126304191875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27757364316436345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8699116771614587, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0925427237536381, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0074324797964564, enabled: true}
  - id: 3022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.636153753183237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04006324037775075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38742826501547056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0157837982184919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7562855136420643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21775954265249525, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9660681300610949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8053213509413013, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9445730261137772, enabled: true}
  - id: 3023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9353692162768197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9111814794535578, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6073224953437923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2975818681404094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20851159570048602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3890864982723723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6264514868950621, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9142628420679961, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9900252886525933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9361644102090023, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45040732009106116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20354345719191835, enabled: true}
  - id: 3024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7687248659215004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6073224953437923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5805628280683761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.383462325990822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4923378690485535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6282882814628493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.39795970737654, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09912682487683146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4150085929385612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9720381709419258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9349054921081377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5064343242612501, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8640372515932166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5677466364697765, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5007153463993095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3232054853328157, enabled: true}
  - id: 3025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8299714194843757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8911373753048764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6676624513177964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.210678115575494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04006324037775075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.106283214372084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.083307292052009, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0121603547460947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07054336924089055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5185850721273881, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.750242639368599, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7096581643147095, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8118688143411421, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0435970521018498, enabled: true}
  - id: 3026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6282882814628493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2463412117950345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2171267119651417, enabled: true}
  - id: 3027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17516624971191785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6073224953437923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4378543243579658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.16805030792967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6752479338249248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6475760196741599, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9419982470201465, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.093510635920516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7775399327916391, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8232312650628848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.194579521023002, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9400794250771084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20354345719191835, enabled: true}
  - id: 3028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6639366453106026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5944802538136678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4985341116006294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48788527114783126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4535444632006009, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.205878912535708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15374115637220076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2431834009315575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4784597037444272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010878310200717944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2200487677925786, enabled: true}
  - id: 3029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.531706188658494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7687248659215004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3627411001001546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03357329762647243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.012706969840388771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14377083698000698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8300677094133546, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9464338820543453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6298050561500903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.028840892101873, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1361417209311131, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40379296646944396, enabled: true}
  - id: 3030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7806580746146334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9377958051469437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23794169933224807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5112965221293437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9692331541970665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5158940207082926, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5562540873963467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26710621263915857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5222955253098664, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9588468235008341, enabled: true}
  - id: 3031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9556632620636886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.42766835338495013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6676624513177964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3627411001001546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3103813040620143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2499524651904554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6282882814628493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4385719719936416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15709690345107624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2739055249836031, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1584502463734444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5924977511399492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9400794250771084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40379296646944396, enabled: true}
  - id: 3032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3708037224075198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.42766835338495013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3627411001001546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.16805030792967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6752479338249248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6282882814628493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5554155407180317, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6987121795123012, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7775399327916391, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.903418393193308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8232312650628848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5979486710901063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9400794250771084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40379296646944396, enabled: true}
  - id: 3033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1211954421745587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9556982276585189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5555708420744274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0194372194741308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4157061593070963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36085609085712445, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6359230791134007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9575524865833454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.35714875210973396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7043152028319781, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9900252886525933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3115568964107265, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4150323371922666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9275335531402464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.227016398514476, enabled: true}
  - id: 3034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327302600743558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.42766835338495013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5799017738439285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.169944508507578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03357329762647243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.240294191557421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10493377213642296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.510074287723252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6499273875301061, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9464338820543453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.040423196868004885, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.44519285452231305, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2949120481842264, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3554992736394458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4150323371922666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9400794250771084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2515377209534708, enabled: true}
  - id: 3035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1313593521405876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7238934383422033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.508111620331504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2428766880387577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.768537708207865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7224461354664617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19893055504523127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1660313823282259, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6321031886633821, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06194498527392844, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0558881895426833, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32670555585846245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.019705001827409, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26710621263915857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5284119902556106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8453759510612635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9588468235008341, enabled: true}
  - id: 3036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8917039320775677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7687248659215004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38426673735116745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23959731357549222, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19893055504523127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4896245574337451, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6321031886633821, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29349469376982945, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12082031195329934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9349054921081377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10583092625322954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8640372515932166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0079088432053922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8453759510612635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2171267119651417, enabled: true}
  - id: 3037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6639366453106026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02220668371211776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4985341116006294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21954139388197702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8164887230777871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34184556664748833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7007126304191875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.059757915085231844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8699116771614587, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3591346267506439, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010878310200717944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5216489287691124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2200487677925786, enabled: true}
  - id: 3038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3028194563374218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6676624513177964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6628810426569047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04006324037775075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1117642644385397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.106283214372084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0157837982184919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7562855136420643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5185850721273881, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03427998703214796, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5924977511399492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.007203661670733025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8118688143411421, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0780288282083494, enabled: true}
  - id: 3039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.190060452119355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8868246006402852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4105508551253674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4332559492145974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32007316242915806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5964563791125235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9695969282334069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20607035508094984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.811535397204572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3066533100194295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22511421354038633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2169085690622468, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9644855612801791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12691079411555561, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.223592217309782, enabled: true}
  - id: 3041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9028102626956858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9550413743953237, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6003859484188399, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6284851731102354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8540985888570685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6576848025350932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.975240172577587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3351497643824204, enabled: false}
      - {innovation: 12, source: 2, target: 7, weight: -0.03187985921855832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0855990405274833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7891023967396198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48215321686312695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1595308527944399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.935871007377763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.829239869537064, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.7531918670993375, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.8063642970770832, enabled: true}
  - id: 3042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9695969282334069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.178287876267817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7880696796851063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.340168239145826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02471248376806584, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3066533100194295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9974026640472955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1595308527944399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5702634876646483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.829239869537064, enabled: true}
  - id: 3043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0128373604124667, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9319111550151642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7321159430625599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01752468161241527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30948048146149054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1102152549266622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8166892496230698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6685980150417172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.089708434153867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.330136649588637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.09676108074085, enabled: true}
  - id: 3044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9128708228786391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.535410433686477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5310919437704422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7642569657885739, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6391832303910923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3445635138921483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29742876991434175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9698356979821183, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7084309183892303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6509980649640914, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
  - id: 3045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9695969282334069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1256081010636407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.178287876267817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.011637729297865551, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5744227203544567, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.721797695691617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8044929820417506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3066533100194295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03187985921855832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4648095025942927, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2345057560496726, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.55396563490111, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.4720533951720087, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3351497643824204, enabled: true}
  - id: 3046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1520580675302707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.660004670561825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1805135165984064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.07120714338311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0223578553540316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.005434899645527569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.067144703279516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22511421354038633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5465695886565372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11342195707591507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11623461045814065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.529896844794686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9962294534251284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9608201917051291, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.185297624291611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36833049168116216, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1259254635306761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.469146486707393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
  - id: 3048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.156348714297729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0364737006305114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0232324656348757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.072507729337012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6026300662175925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.765986221166943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15067457227802894, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.160640796200589, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.639456418964572, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4249561119553035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6758820994933474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33836946552045855, enabled: true}
  - id: 3049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9128708228786391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.198601830612694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9695969282334069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.178287876267817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6391832303910923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9097063739566551, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.005434899645527569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5352477210396558, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8507841401818327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1595308527944399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.829239869537064, enabled: true}
  - id: 3050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1805135165984064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0875464239870845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30948048146149054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8749747522243212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8448029200683456, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8426810797903719, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1440526668827613, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4249561119553035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33836946552045855, enabled: true}
  - id: 3051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9128708228786391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.535410433686477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8909566325073528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0463715769027577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.07120714338311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6391832303910923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3445635138921483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6228236627518017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0271068596444812, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16668471811368418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22511421354038633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1350496058913064, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5600311744002595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2111101931052337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5142182778259141, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.190060452119355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8763599232729813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4105508551253674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4332559492145974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7532245199694084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6918090571417818, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10779997872940794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09044844588991624, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8302330789568482, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7137813769825939, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1486198342359706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1988457992093166, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4143085732922511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01752468161241527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30948048146149054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3001673672356198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.979561418362315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
  - id: 3054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2595002509062305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6809540151847377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.827331802170435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8540985888570685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43000875296298485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6576848025350932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9567436627389742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16524301607737102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41753682875554493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7506189925407367, enabled: false}
      - {innovation: 12, source: 2, target: 7, weight: -0.03187985921855832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7891023967396198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18601369376080096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8199476312200353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7312578335096223, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.7531918670993375, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3351497643824204, enabled: true}
  - id: 3055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.190060452119355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8910393869768405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0263659645938403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7631896114508119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6302722468365682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6746319986993887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.340213826397209, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4902912002389617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.14013477054592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7771084380167119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31777882195908086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7758057218540252, enabled: true}
  - id: 3056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9695969282334069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8824921203448337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.178287876267817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1476720526526853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.340168239145826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3188359287866206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37448890187831185, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30948048146149054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3066533100194295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0928248539434566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7084309183892303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.057313323577020236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.935871007377763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
  - id: 3057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25721654795124405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9695969282334069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.178287876267817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.340168239145826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8521541398626749, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3066533100194295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4479590575748074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5542297396873739, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2801669679792904, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03535174902221652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.935871007377763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.829239869537064, enabled: true}
  - id: 3058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3878556734506118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3871227310886671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1692359109189647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6398950421282807, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1119019814828328, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07083721119626674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.979561418362315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
  - id: 3059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5823522953570893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6203556202307479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8764146749669788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6123175149009092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43000875296298485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6576848025350932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8044929820417506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7360376175711023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41753682875554493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: false}
      - {innovation: 12, source: 2, target: 7, weight: -0.03187985921855832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7891023967396198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03058837202899034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.342858024318235, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4110286343138601, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3351497643824204, enabled: true}
  - id: 3060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9128708228786391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6794080200939576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6391832303910923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0904955789142619, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.005434899645527569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22511421354038633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2473220371792233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06149532672858171, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9410709599426488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49175680057570587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0063394615992687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
  - id: 3061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.248579837218177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.858334354591969, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0636962219136827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6788781834275412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8826229281815621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9917751636163585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8046305346127645, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4355665479527955, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0296072049997702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7752931248450246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.270549294472537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
  - id: 3062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.065704615357188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.535410433686477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0463715769027577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.943119190305493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3445635138921483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4332559492145974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5600311744002595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.04991787219938432, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0463715769027577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6391832303910923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3445635138921483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4394558580009249, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6026300662175925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5709170338772921, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22511421354038633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5672550870825108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5600311744002595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1103275520958382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11440894943902963, enabled: true}
  - id: 3064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8353783589130855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07773623143272135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7949743474241635, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.779671479311127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22511421354038633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5345797231689706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7771084380167119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0893754512126739, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33836946552045855, enabled: true}
  - id: 3065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.695887384783392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2692176577703051, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30948048146149054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43192137856105794, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6981055994567003, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.979561418362315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
  - id: 3066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1382635442191926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.575478574071474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1884875077123875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.058385584310996365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.095017984150268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9816462732581124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3016052794543878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22511421354038633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1355368911155006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12812729462935318, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7020988475733703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6356791791288102, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3351497643824204, enabled: true}
  - id: 3067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9128708228786391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.535410433686477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.889353720157049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.362193981766485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.07120714338311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.515567282846136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.095017984150268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8429142877531891, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40246807001461593, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7363085545884274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7020988475733703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.807624300075155, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.47941766600034064, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3351497643824204, enabled: true}
  - id: 3068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0232324656348757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8868246006402852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5591830839480593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5077828495557577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03518353115634176, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4230104613480954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4138124938862669, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.734770175048938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.029372893259649, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9644855612801791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6542516183274243, enabled: true}
  - id: 3069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1382635442191926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.694495330166417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7642569657885739, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.011637729297865551, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3350118576553027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29742876991434175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30948048146149054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1427596267005895, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6765158525524051, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5415159957857845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22675940036779535, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3285741131320248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.057313323577020236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0194127171252467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5301956515776396, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.3798536010648199, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3351497643824204, enabled: true}
  - id: 3070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8982101765485253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9142816797695699, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8067325199878207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.566227067552835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30948048146149054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4242950038091544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9633728301033186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.057313323577020236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.979561418362315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1081316051920715, enabled: true}
  - id: 3071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6177227466218735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0801812539239535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.476719487566744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44378361426118973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5261369635208439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8984702390891831, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.062426098683693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.002768954987172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5557774122187635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.242859856902235, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9024770983100658, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
  - id: 3072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.190060452119355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4111852512162555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6271337499096683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8868246006402852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4105508551253674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4332559492145974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5213821612641224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8135937757128375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32007316242915806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38984784306952736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.190060452119355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2799839199242644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.554062121237021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29742876991434175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.304107132021776, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7084309183892303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42492896757097576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2119370746940055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9695969282334069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.178287876267817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.807879653907239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.340168239145826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5794136180791558, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3066533100194295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0567138500736135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1595308527944399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.935871007377763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.829239869537064, enabled: true}
  - id: 3075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.089505091655561, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.792787780307887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8114262961674701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2215122962919147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.005434899645527569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.779671479311127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0937758054439326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22511421354038633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5600311744002595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7771084380167119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.979561418362315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9398383673379866, enabled: true}
  - id: 3076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.156348714297729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.511623492322096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.596096147307343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8516790567518988, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43768161071416756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3066533100194295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0015589262963696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04445806730921836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1595308527944399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.935871007377763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7758057218540252, enabled: true}
  - id: 3077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2595002509062305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6203556202307479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5517110622326515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7642569657885739, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.185297624291611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4490157147125633, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.052053647662197555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3351497643824204, enabled: false}
      - {innovation: 12, source: 2, target: 7, weight: -0.03187985921855832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06416792899145525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.558156595244437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7312578335096223, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.7531918670993375, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3351497643824204, enabled: true}
  - id: 3078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6118988166964168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1805135165984064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.340168239145826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0851349090209729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6026300662175925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8707082533669929, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3066533100194295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22511421354038633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6707579414851639, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0822937235740016, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4249561119553035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.935871007377763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33836946552045855, enabled: true}
  - id: 3079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.156348714297729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.3846710783613405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7631896114508119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.639438010717626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7437045428286124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1575620246647138, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7771084380167119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.433872870901975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7758057218540252, enabled: true}
  - id: 3080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.756442008809827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8868246006402852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4105508551253674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4332559492145974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8409529333275804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32007316242915806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7963476501685394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5279897419262989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1805135165984064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23897199183513496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6026300662175925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5709170338772921, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22511421354038633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.414894096316219, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6885762969847181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3010419865954312, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4249561119553035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33836946552045855, enabled: true}
  - id: 3082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7603017763566006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1805135165984064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8210111302379879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0031488659423599685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7359739991564624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6026300662175925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5709170338772921, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22511421354038633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3547842373342815, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9644855612801791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4249561119553035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33836946552045855, enabled: true}
  - id: 3083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5310919437704422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08176660153274036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.043805342669706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.77253116048128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29742876991434175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30948048146149054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03187985921855832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5180249851078464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0194127171252467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4110286343138601, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3351497643824204, enabled: true}
  - id: 3084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.756986179054068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6979954034162121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0394092963611314, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7631896114508119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22493691807081317, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0027913080974324, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5672550870825108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6260217564244095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9224198903732532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4232273743431278, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4249561119553035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.979561418362315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33836946552045855, enabled: true}
  - id: 3085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30873730189105686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5310919437704422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8540985888570685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.185297624291611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38612938507554156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30948048146149054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.534419598353021, enabled: false}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1916044217935272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5272198466161417, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.0999760511609256, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3351497643824204, enabled: true}
  - id: 3086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4093134824166267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3749463540711493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.591264017921351, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7175940770244715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1102152549266622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1848069773845158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.961897722685913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1595308527944399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.979561418362315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2483626567301242, enabled: true}
  - id: 3087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.457345752551887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.688000549815067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4935322947121549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5609330624841355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9761169955428026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2335074014978218, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5803607084052115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22511421354038633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.087482529458233, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19439007594909252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5603694266537227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4110286343138601, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.248506164356162, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3351497643824204, enabled: true}
  - id: 3088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2595002509062305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.412096424866462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6203556202307479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6284851731102354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8540985888570685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43000875296298485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6576848025350932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09394503196960652, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3351497643824204, enabled: false}
      - {innovation: 12, source: 2, target: 7, weight: -0.4348200667601646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.813214651793008, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7891023967396198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3766329078389263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03058837202899034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43354668941895735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.342858024318235, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7312578335096223, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.7531918670993375, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.717069011332737, enabled: true}
  - id: 3089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0232324656348757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1805135165984064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8210111302379879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.603062292249085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6026300662175925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5709170338772921, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5820717347018393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.841493061738557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9911658930137398, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3283672208624537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.979561418362315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4195560390872324, enabled: true}
  - id: 3090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6254932469819052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01752468161241527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.779671479311127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9911658930137398, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.979561418362315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7758057218540252, enabled: true}
  - id: 3091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.190060452119355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4332559492145974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22476956737866208, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.641751680045356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2106387678244959, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9102727796263826, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6496168043406412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5103961323831461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11979849837989964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1805135165984064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1810660039000576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3048427664687565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8044929820417506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30948048146149054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2104053837749481, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5672550870825108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0888287095854632, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9489789669186524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7020988475733703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4249561119553035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0194127171252467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33836946552045855, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.2085791907506476, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3351497643824204, enabled: true}
  - id: 3093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.190060452119355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.266764313590725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8227922784904118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1549812610027339, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6049186617888825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4332559492145974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7179069497182373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32007316242915806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.520647058591336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9695969282334069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.178287876267817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4878344777539675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01752468161241527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1102152549266622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.207882177074084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.012010791649299, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9774623873534694, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7295680774938162, enabled: true}
  - id: 3095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9695969282334069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.178287876267817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20912048941804282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25188617305299055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21182384446646219, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2055009653312041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3066533100194295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.670147541312979, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1977734829815634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9708604768476621, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1502973265838662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0991064782901236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.829239869537064, enabled: true}
  - id: 3096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4810494302009529, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.86030983763951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0232324656348757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1805135165984064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02221600636131338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5926902522133632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6026300662175925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5709170338772921, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22511421354038633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5672550870825108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9644855612801791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4249561119553035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33836946552045855, enabled: true}
  - id: 3097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9128708228786391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.535410433686477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0463715769027577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.07120714338311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9186161682841092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5041592473043974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1948954198414097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6560286187687825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1102152549266622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5714154854179123, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5600311744002595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.728029072496114, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2007521044916802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5489472930777383, enabled: true}
  - id: 3098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1388360817969871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.700553781007118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47843277079255125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.334754338885215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01752468161241527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1102152549266622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4694900058434208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.538852618992148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.717051445169562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33836946552045855, enabled: true}
  - id: 3099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3330103263681523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8991982890935228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6911803843941178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.185297624291611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29742876991434175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7018780674347785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04358681336194725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7351947687937922, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.160596512769308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [3000, 3001, 3003, 3004, 3005, 3010, 3011, 3012, 3013, 3016, 3017, 3018, 3021, 3022, 3024, 3025, 3026, 3027, 3028, 3029, 3032, 3033, 3035, 3036, 3037, 3038]
    representative:
      id: 2925
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1012656950114297, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1211954421745587, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5051152970700699, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3572429992760029, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8857903174404962, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.170134848035176, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.016248312256261443, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.33942844485146395, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8738544257279536, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8699116771614587, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7053239358613328, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5355359293438826, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9900252886525933, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.9998912851560742, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.08268527487818132, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0771147310990723, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.6481466335989612, enabled: true}
  - id: 19
    best_fitness: 9.957726913874827
    last_improved: 29
    created: 19
    members: [3039, 3040, 3041, 3042, 3043, 3045, 3046, 3047, 3048, 3050, 3051, 3052, 3053, 3054, 3055, 3056, 3057, 3058, 3059, 3060, 3061, 3062, 3063, 3064, 3065, 3066, 3067, 3068, 3069, 3070, 3071, 3072, 3073, 3074, 3075, 3076, 3077, 3078, 3080, 3081, 3082, 3083, 3084, 3085, 3086, 3087, 3088, 3089, 3090, 3091, 3092, 3093, 3094, 3095, 3096, 3097, 3098, 3099]
    representative:
      id: 2991
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.0232324656348757, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.1805135165984064, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0661511204987613, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.01752468161241527, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.888844821516078, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.22511421354038633, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.5907341305902412, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.08715133926125562, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3104645847109824, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7030048959450383, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.33836946552045855, enabled: true}
  - id: 36
    best_fitness: 0
    last_improved: 30
    created: 30
    members: [3002, 3006, 3007, 3008, 3009, 3014, 3015, 3019, 3023, 3030, 3031, 3034]
    representative:
      id: 3002
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.140918998601275, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.13375414317870105, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.6628810426569047, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.0240415037325565, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7770167291595709, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.405089918851147, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7757909114434156, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.5152594521822533, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.1075496980015096, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.1584502463734444, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5924977511399492, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4657401673731961, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8069749206391126, enabled: true}
  - id: 37
    best_fitness: 0
    last_improved: 30
    created: 30
    members: [3020]
    representative:
      id: 3020
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9725675278187318, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.7238934383422033, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.38426673735116745, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.03357329762647243, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.951192645541636, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.5529282657535912, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9693661510264776, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3113883671044417, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9464338820543453, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6298050561500903, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.1469044264168118, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.827870446242961, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.0490983790573014, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.516460157270256, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4729267649073446, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.615762874991715, enabled: true}
  - id: 38
    best_fitness: 0
    last_improved: 30
    created: 30
    members: [3044, 3049]
    representative:
      id: 3044
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9128708228786391, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.535410433686477, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5310919437704422, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7642569657885739, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6391832303910923, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.3445635138921483, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.29742876991434175, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9698356979821183, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7084309183892303, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.6509980649640914, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
  - id: 39
    best_fitness: 0
    last_improved: 30
    created: 30
    members: [3079]
    representative:
      id: 3079
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.156348714297729, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.3846710783613405, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.7631896114508119, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.639438010717626, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.7437045428286124, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.1575620246647138, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7771084380167119, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.433872870901975, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7758057218540252, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 495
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7154724532022283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16842772207783496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9758396148832427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7934105579718683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8143682691901567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6906561795117242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33573602144350434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46200827307246034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22388090670642313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5577990835891088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7171292555476915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1537456569883454, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2271358270439935, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8566324555610094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49006654293808993, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43560668565919286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9077020431041463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751475455661905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5782808221459098, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5638762465532483, enabled: true}
history:
  - [0, 4.992155354079784, 0.07072379862667398, 0.5345490270426279, 0, 88, 4, 6, 20, 0]
  - [1, 5.045234774094885, 0.1476648721367901, 0.7426410512721179, 0, 172, 5, 6, 20, 0]
  - [2, 5.045234774094885, 0.17998793721605216, 0.762664757765309, 0, 211, 1, 6, 20, 0]
  - [3, 5.045234774094885, 0.08276831953659414, 0.5303060660129354, 0, 300, 3, 6, 20, 0]
  - [4, 10, 0.196005774595006, 1.1491904084695497, 0, 495, 1, 6, 20, 0]
  - [5, 10, 0.13698647532232164, 1.0220799014707083, 0, 500, 1, 6, 20, 0]
  - [6, 10, 0.1773741933950361, 1.0494995282225568, 0, 600, 2, 6, 20, 0]
  - [7, 10, 0.21222032688648562, 1.1019491413958324, 0, 700, 2, 6, 20, 0]
  - [8, 10, 0.1721995232951038, 1.048822058139897, 0, 800, 5, 6, 20, 0]
  - [9, 10, 0.5894417206142974, 1.8869757185142628, 0, 900, 3, 6, 20, 0]
  - [10, 10, 0.266349274812368, 1.1303082088614003, 0, 1000, 5, 6, 20, 0]
  - [11, 10, 0.3495746194811031, 1.3408221792880632, 0, 1100, 4, 6, 20, 0]
  - [12, 10, 0.4011335464830376, 1.5741647635164877, 0, 1219, 4, 6, 20, 0]
  - [13, 10, 0.4722044429043061, 1.3880642387291386, 0, 1300, 3, 6, 20, 0]
  - [14, 10, 0.5507076809915654, 1.5655447801914397, 0, 1449, 3, 6, 20, 0]
  - [15, 10, 0.7030048548807883, 1.9605596518907198, 0, 1500, 4, 6, 20, 0]
  - [16, 10, 0.5347070202436559, 1.319495378777508, 0, 1600, 4, 6, 20, 0]
  - [17, 10, 0.40336669138885717, 1.3817270425863721, 0, 1700, 5, 6, 20, 0]
  - [18, 10, 0.7171597255569911, 1.9995282514817072, 0, 1815, 3, 6, 20.01, 0.01]
  - [19, 10, 0.5315048123346523, 1.8546347868104824, 0, 1900, 4, 6, 20, 0]
  - [20, 10, 0.35706505208210104, 1.5830412077020743, 0, 2000, 3, 6, 20, 0]
  - [21, 10, 0.38090297028329145, 1.3875038984554875, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 0.36594880314763595, 1.3313138550213512, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 0.6536502149767799, 1.880001671091117, 0, 2300, 5, 6, 20, 0]
  - [24, 10, 0.42534028141564073, 1.4633249761537788, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 0.399970528331304, 1.3741168724464234, 0, 2500, 7, 6, 20, 0]
  - [26, 10, 0.5775801708856114, 1.7077573431146624, 0, 2600, 10, 6, 20, 0]
  - [27, 10, 0.8328675943661744, 2.1789276629034955, 0, 2743, 5, 6, 20.01, 0.01]
  - [28, 10, 0.5893472553473069, 1.9723182461041715, 0, 2800, 4, 6, 20.01, 0.01]
  - [29, 10, 0.65921232618335, 2.0300662345568536, 0, 2900, 3, 6, 20.06, 0.07]
# checksum fnv1a64 50d7571c7ca7a820
