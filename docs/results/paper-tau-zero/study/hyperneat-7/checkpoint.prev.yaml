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

rng: 3913410809257943265 10892286530473394983 6058800933930272665 9841418267956576826 16836644142125628893 11376839823745383791 590621717186872758 9291533118740056521 15913790666625829068 11900094448718363968 7816827483323762283 8309955262478639488 16197891437919191807 5626678751047139452 17447702544009941787 2921933542869358253 16492525030072643090 6143832083125261638 6142252718494812170 2166093543381747172 755241817799499283 13762442242862276688 5503525154457535441 6791631953591702349 13355750222225002070 6628192696838948762 5416930529917040713 2009451972260237817 18381841338436740927 8129607067404835473 9918336888958468029 11112122810615987840 6236780354282195993 15377590045551215485 7483895589846189326 3826569059251363392 18136115337137966982 15681758840930413439 2161101934476160675 11800236749545926880 8034776915885144413 3006864918010949338 8510881000135338850 10897238531944053590 690848859655412471 10320916933874995980 8363685999112220857 15676314771223587033 12684099384017447696 16073524196156092063 4416893852309889001 11066938929588714480 12375742718293846652 3389767649621154577 15075857776726127129 17803162799224858856 3686855272290457419 13365699175360737136 6623137458527326243 9297086533203737313 4017244068908365182 8211178844037151497 3801568692449968146 10163989808360862178 11869553494103877332 13648832385193909258 4627601108463067316 16449710685486083850 5808160189821537274 11880631837466038573 15853155785721231993 15557093957323934317 7478757639755491887 10071000149084148792 2451157170288982030 3652823178322751932 14728953470235808679 5776648922403205417 12426227434088295698 13621295114780381047 3203731567327805373 212075043948471172 7251355853389648303 10139607931576088630 3220361878366614818 11009760974193165173 4996717928758951607 10569573594769184843 3576013556095014241 12701385231284185291 9916436907437379172 10114770851526816129 13554687117119451962 1057990401242907368 11726793728317400604 6046228709887801914 18012156113020529350 16235333875139311100 6227182640477713084 17950056952432812355 1325831069705930427 11717604680935711746 3706620499624158201 516074884075131486 9543291344468201559 13401108046572911808 5514866950511085380 4426060417402794144 2395435607972804595 1089666578750509886 12966214766106231047 4193581194770941359 3875453840770942631 13428091686476060287 6094819961320116327 758121056436076337 12490659942409976079 15652198694391654567 2954317123668736962 1065189233192960018 1933708675329671440 13099391562410049303 6405452565215441973 6285791628962575720 10912426992736624281 7495751097967391777 12667914017807112847 15844674820246966739 8242608598485473264 2573996188924266108 12628729799531747395 12461804992424969020 4018169273394255076 7546346259529501903 12410578852304817750 9462946623933983474 14124702271343521234 15148063119737143977 12292586732367172283 14613260817891960104 10163767902082664361 17264623323617986317 475305509305051317 11269745417376680158 7268605588909200535 4089489941852140327 8573685583473893507 8327039445038108860 4208153385204046511 7853050311488688392 8585813231183829485 9542065379674541530 2236641855580565521 5093276712928049707 1697015299290513289 3757371235785547915 9046911394989322676 7354767119792479434 2271720414237155596 4589891657706353755 13871724266999290385 5443893735105240076 15228239550854907515 16231487188683547528 9274137716440732174 16084327509753116655 551932268050743623 15688202508818741877 3067612781175512168 13142827518041978562 2024604369515519396 376300846099717335 7468300439815411512 7729630118830566227 13682181597446230205 11783571740700501517 4621989033791511881 17294113411245402739 2784275736151400721 11722252433880052666 9614806954248751851 6654627571757152945 13454632305209686569 15333311005832511949 13659724094290647345 4022297078223301417 6593633364452901856 11610973751245390833 4584433881761581698 11899553035119774728 17039290490247323394 12285412154011548159 10082154726056896705 11776559689280537067 3032955621259887016 16253558543358653067 8048667745788586900 8724175064755923289 5139718342919826410 14880174113423498508 1850099430358929448 3787560246162003898 3674576996878632949 5783804102487139976 16664005636848261153 8107205380088307128 15944783734113619635 4038460903808412084 25461848649821240 11232798960849619381 14380426141518527261 177613010181943297 16108483402662735448 9104239873603797318 15852118918918529264 5984906113953272713 11158177336763478121 6342800097401602336 17254808880283618642 17111209005590824017 3334938486286109356 8493217922907198039 8154934644962421050 14107477529467638176 6724163363014280375 4024214065458765373 11490449595345759242 4440897362513971813 7470695923294046490 11124977240663289258 18389910161979492211 9055299285579831662 4455429738333185983 17569674053354801504 6931530598706575975 17479736072528356999 15065235080978612771 9285506049035686582 9884768746111718757 3292448634195761424 6929648610454191099 1170989536574471042 10165809207584682257 16862564767924427255 1782169916120703069 4009020409955302188 18259076297860726838 7840044856184394900 7123223652299271815 5139470936917947409 14299168517645888400 6941596881847880672 11699986051308438245 11981415975838340853 5430761299535699498 9090708777466246929 10603373026021719837 8456466595707096748 6681360276294828488 15263507102690053103 445165215970417287 6186460308853605495 1029837581151393843 15728217198117583410 14701606274602016287 15155273375999745893 17840152469944193416 14481033303485354316 12164475587470020822 16805634754307731263 11731936908153098901 11509918337678887506 5674737400230226911 16821352241061705637 10896351352051543149 11244177161701072258 14861832793127420465 18225433569554121384 2893254909852177010 1072342717094438683 3721998303932001500 1869704056969202174 7135023781539966090 351190862051007624 9750787804719446938 3892072866772315424 63131229329460263 10675563318415884610 3143235889452661097 2540544856260178180 1876076117369093707 13500583957011775231 7992569110461511386 865358236824563003 16640768625515824500 10763688563994591704 8464256500343236726 10866659319078337447 9256792899746545697 7000522869922357771 8271840124679014866 11678143670909299024 7402900348475639672 1785212772362792826 3161280737232411190 8401351134020549308 4929498212229864913 17430847489280217210 12151965798981069735 16070626363499162610 2546441814392630707 13257362897767336210 248
next_genome_id: 10000
next_species_id: 40
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 7, 10], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [3, 8, 12], [3, 10, 16], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 6, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17], [11, 5, 19]]
  splits: [[0, 6, 9], [1, 6, 7], [3, 5, 8], [3, 6, 10], [4, 5, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.105380510453248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6241138889125919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8965895489647709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1974874036347516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48818791543317713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5072360690018192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6530024757503217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.018063890522184746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2344837071917627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1974874036347516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48818791543317713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0816281050647714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8237829867003792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.007207410650768908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2344837071917627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2562592607644842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22670794716216133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.184752535947122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.105380510453248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6241138889125919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48442422268808016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27275583879775567, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8952137079101716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279864800740367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0902192159868433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45272229755946414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16331637452946637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1836610490316906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644064803657431, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14998304458660072, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1132760998164843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.105380510453248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.802657290495179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8524619477126316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8965895489647709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14998304458660072, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.117063846725712, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0144951642818285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1914426984428086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0826769868853656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28766306133418384, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.939049783072061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28200845497533245, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5906121783060239, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8872606633269413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5901679085085849, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1914426984428086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.552219182454059, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46667472907008584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.640875213838211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2642749088392455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2589238238741679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5906121783060239, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43618529095055614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3606310065564307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.703654050609457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1914426984428086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.93689989315758, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7030690605725961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49015979044051516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06411714232687121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30579387107961953, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8952137079101716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279864800740367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.161886384851302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3802323560801906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.762135243785029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.640875213838211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4398783535094974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.040139638723433235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2990924444983668, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2603946487242441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5232834196262646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.34549606720182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0816281050647714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9321273432190496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.640875213838211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5481090016845411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22670794716216133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.461156069435974, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2603946487242441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3606310065564307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32165968149706026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0816281050647714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8237829867003792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7030690605725961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.675657574136612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49015979044051516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6307028749010427, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23449006721897914, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1974874036347516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279864800740367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1914426984428086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0826769868853656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46667472907008584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.640875213838211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5170071560513314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2589238238741679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5906121783060239, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0356560207802008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279864800740367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1914426984428086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0826769868853656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46667472907008584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1912539325257572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2589238238741679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5906121783060239, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43618529095055614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1009455629591636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.606134859883385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0816281050647714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3802323560801906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7030690605725961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9602508232389511, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49015979044051516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22868544818551217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5945058179673128, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4490760950006547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0093372922048616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.703654050609457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0816281050647714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.094519313957293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7030690605725961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.019824329086339, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7347078229229514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31757415481831164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5945058179673128, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43618529095055614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4130334454065614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.703654050609457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1914426984428086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.93689989315758, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7030690605725961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7811854748369127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9382385983517971, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06411714232687121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4138328837331374, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2603946487242441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5232834196262646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.34549606720182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13716635114898357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8237829867003792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.640875213838211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5635729781281362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22670794716216133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2603946487242441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279864800740367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.207933662631012, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.161886384851302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3802323560801906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.640875213838211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1945414220058863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21890564841540877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14778909249907324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.390724896186383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5630827306797372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.1371485978473475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7030690605725961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.713491014076076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2713710783560512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31757415481831164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6276047799375213, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.016392100496637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6305126641136107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8965895489647709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.164479303308503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8682458616530884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3638287626942747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.290072656244104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5497577535050059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9629268291818809, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6276047799375213, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1974874036347516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279864800740367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8326863701579368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3801775227055253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3802323560801906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2344837071917627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1945414220058863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21890564841540877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1974874036347516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48818791543317713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9273688407018346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8237829867003792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0010073030389269773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.640875213838211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5635729781281362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.26765527774398695, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1974874036347516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279864800740367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.223259733121736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1914426984428086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0826769868853656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46667472907008584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5180920606812442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2589238238741679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5906121783060239, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1974874036347516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.527945166556696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9723390332858126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.104479764996638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.516184189226841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8652979986518631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.004085023382578323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6529169594216673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6101072894832094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6241138889125919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43618529095055614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279864800740367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1914426984428086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.93689989315758, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8656168701515292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.640875213838211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2589238238741679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23449006721897914, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43618529095055614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3606310065564307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.138071676666109, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9444326200390777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0826769868853656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46667472907008584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8515904165538433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2589238238741679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23449006721897914, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8952137079101716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.390724896186383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8971097919726083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.1371485978473475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7030690605725961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49015979044051516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5945058179673128, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6294912108065909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.390724896186383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.069239316558919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0816281050647714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3802323560801906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1945414220058863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21890564841540877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8265276184095302, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3583101480423172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.161886384851302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3349299510719357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3418641574484769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20371125406662827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1945414220058863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8965895489647709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43618529095055614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1949770116192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.34549606720182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1914426984428086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8237829867003792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.627060331855688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5635729781281362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22670794716216133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23449006721897914, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1974874036347516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2904937912370507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8470796477280187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6529169594216673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.007207410650768908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2344837071917627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.509580232877406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48818791543317713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8470796477280187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6079647562567514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.007207410650768908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2344837071917627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5437170445014005, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1974874036347516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3606310065564307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0682551020741613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.809211764385582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6529169594216673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.007207410650768908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9869176170822729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06411714232687121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10738542911883281, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2920811404120789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2996199979896528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8470796477280187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6529169594216673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11271545340170575, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2344837071917627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1974874036347516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7867715767132676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8268524491158717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8237829867003792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45376383234924234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.640875213838211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6217018244773638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22670794716216133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0610743710508226, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.105380510453248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34320245562881335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6241138889125919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.001757207227235269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5132376344813863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710879458280548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4087022201355208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.932435671857009, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6529169594216673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.007207410650768908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1836610490316906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8524619477126316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14998304458660072, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1974874036347516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48818791543317713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7080444671655877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8470796477280187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.105380510453248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16705264256116253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5917239490335259, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.164479303308503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48818791543317713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0816281050647714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.835792730809317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8852872379090795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2344837071917627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5335987592411768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8968985906581146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.647875857164539, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.562896169057549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.272025207938046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46667472907008584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.640875213838211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18734243598001452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2781963921494361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23449006721897914, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43618529095055614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279864800740367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0829714755638455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0826769868853656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46667472907008584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06411714232687121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4639590172171556, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279864800740367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.207933662631012, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.161886384851302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3802323560801906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.634023262181904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1945414220058863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8965895489647709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2271253584826309, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7899356327509728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.069239316558919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0816281050647714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6150662465632055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40754242717776573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18026162629018383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8965895489647709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5945058179673128, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5015185731251519, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2546094494343856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.898472172640481, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3120949775298807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2499409551675931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.47535027279687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0966546673933255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.018595384653679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3120949775298807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773747734671706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.000642866317554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0442188894020443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4796489552728027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07538440724207923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9117797852960556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5528092372899336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.061260116195998277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49479840777845535, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3239256861612481, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2740923302970502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7169833967414802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.1371485978473475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49015979044051516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45558214622738147, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9156105841602584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.345765059835939, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.533124011719534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17579267391792097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3970762594036104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9362007873088498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47151831425481205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.765798649271201, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773747734671706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2740923302970502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7169833967414802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.1371485978473475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40251953083067826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49015979044051516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34980020128167144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9774268575034007, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9461220276252285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10819011627529199, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2134364122475818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4039541122900368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.030734543058048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1966247506491476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2696826944335142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.018595384653679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6563321829521875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921586534927989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.887069279206959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.282149512264526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4171214982920821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0730244585589501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26615337237720227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03187180075957644, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4701134721862577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1966247506491476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0041367058969324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6811794996564444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.392547678359846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10819011627529199, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38327468373636764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2556354444159064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1579771329896853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4293277446958528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.6925439348871585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2450592437356387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.000642866317554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40251953083067826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6563321829521875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921586534927989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9156105841602584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.851212648159302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20804795471741522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.312034929450887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40251953083067826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17166316828359562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47151831425481205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.017604073507211382, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773747734671706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8884143335690622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2413793235659019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.312034929450887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40251953083067826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0945623316777553, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03762383546126011, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07909377796518961, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.652880579727468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9199122349967612, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.90332673909522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1182223376535596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40251953083067826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9103131935891802, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.061260116195998277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2256221713629267, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6874861649842408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3684247531435603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9102634240400143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20745888842474272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.580811168483208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12876384053402046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14309693279593777, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5456354007510598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10819011627529199, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2909780718846502, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.252822186430117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6563321829521875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3742816426038162, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5269556682365366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.018595384653679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40251953083067826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0577364949993182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6563321829521875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921586534927989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14309693279593777, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9748614737931374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137209151474285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.841987778803719, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4129313290418928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5525573760803765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.38280171924588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4153780565421386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20804795471741522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3112602432228035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6966441836901858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3268410158698762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.110052069300101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.017604073507211382, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.317798678804418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.186042547081024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9149859979880017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.151979318207961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5525573760803765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1091022704850997, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2831014427444105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773747734671706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2740923302970502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7251837579391036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.1371485978473475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3807434373877291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49015979044051516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34980020128167144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5941298734990172, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.088791920078092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1966247506491476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3773999072631843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5510604322806945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.935375213294866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2909780718846502, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6563321829521875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921586534927989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9156105841602584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20804795471741522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.22851353886903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40251953083067826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4366049002118932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1063120528059476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7480299824456518, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.269032742677227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.312034929450887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.262986513884985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47151831425481205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5636923979674986, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.282149512264526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2576804541816546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4796489552728027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40251953083067826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8907696220576795, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4033159001744282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6055827854449911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9419089029657022, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3742816426038162, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.269032742677227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.018595384653679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40251953083067826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.580811168483208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14309693279593777, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6620472751686519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9104180248452232, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.6925439348871585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5080646824266153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.000642866317554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0442188894020443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.312034929450887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40251953083067826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5528092372899336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.061260116195998277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07909377796518961, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3293495219024463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.362865761031301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40251953083067826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7595654334447985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.580811168483208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14309693279593777, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.317798678804418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.413371662447381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.929171191610457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.624398645976046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4266091900393587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9910933197001819, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1483176585167318, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.317798678804418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.792149304841431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.519914513996437, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2909780718846502, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.199522391294297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921586534927989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4002313708835805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3742816426038162, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8736606144024894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.580811168483208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6155619238032084, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7523098136601867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3827653430390168, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.101265447898799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1547291239442878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5156896312748451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137209151474285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6919581770052843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.995312745145364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5525573760803765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8385217982435242, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.221805108900717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.018595384653679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40251953083067826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2759587178466962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.580811168483208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14309693279593777, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.786632549728106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.775486279335468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20804795471741522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.312034929450887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40251953083067826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47151831425481205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.017604073507211382, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.317798678804418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.413371662447381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3773999072631843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.3333312917805955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7350941022860882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.305655565819084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6563321829521875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921586534927989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39102699207762315, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7536917628582436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.413371662447381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.199522391294297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.405252971246137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3189086255170632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03187180075957644, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.582751610366395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.270585037274024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.305655565819084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6563321829521875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.282149512264526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.014478625915657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4796489552728027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19344054524840415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3120949775298807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03187180075957644, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9419119962945884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773747734671706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2740923302970502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7169833967414802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.1371485978473475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9932135116668703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49015979044051516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04382849725170629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2211312252002249, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137209151474285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.245667582958843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.851212648159302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.269032742677227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.295196846856943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6966441836901858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5525573760803765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.317798678804418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26787254046160114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13789533516891353, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9156105841602584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1966247506491476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1539445325746738, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.312034929450887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47151831425481205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32911139511163034, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.017604073507211382, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1688230496835492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.035369699844930186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739442809015258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1676833899144388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7161191176356887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.018595384653679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921586534927989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8110103567432646, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3875057593900966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4575888493828923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10819011627529199, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.751117415359713, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9247732201363714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4381479909667965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.269032742677227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4796489552728027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6966441836901858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3120949775298807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3024496374312766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03187180075957644, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3742816426038162, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.018595384653679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40251953083067826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.580811168483208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14309693279593777, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 9, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137209151474285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0655926566388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5820807720102553, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 1, enabled: true}
      - {innovation: 15, source: 9, target: 6, weight: 1.039506906057239, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9929, 9930, 9931, 9932, 9933, 9934, 9936, 9937, 9938, 9939, 9940, 9941, 9943, 9944, 9945, 9947, 9949, 9950]
    representative:
      id: 9834
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2119205632690198, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.37063330379470116, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5118524273125875, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0816281050647714, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.5338879187199705, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5739073976565452, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.9734872951978635, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5635729781281362, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.16397330491592949, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 39
    best_fitness: 10
    last_improved: 96
    created: 96
    members: [9908, 9928, 9935, 9942, 9946, 9948, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9866
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.282149512264526, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.618951048999236, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.062975216427733, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.12787283834112717, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.47151831425481205, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9129881508687699, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.07909377796518961, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 463
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24589007609430513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8752827974842483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7985376354108391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1886056630762787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4542253348036893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8149315367837393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8938643790967893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9013215623292667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4132438022415901, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7748624668775432, enabled: true}
history:
  - [0, 8.054291726415766, 0.1480323973878639, 0.9607938802517105, 0, 39, 1, 6, 10, 0]
  - [1, 9.490108158812623, 0.41728953602174945, 1.499668838493723, 0, 138, 1, 6, 10, 0]
  - [2, 9.869495181367038, 0.4496165834073237, 1.488651097436766, 0, 283, 1, 6, 10, 0]
  - [3, 9.869495181367038, 1.166855787423835, 2.131163594657079, 0, 300, 2, 6, 10, 0]
  - [4, 10, 1.901384160947461, 2.4927817765221727, 0, 463, 1, 6, 10, 0]
  - [5, 10, 1.9024146998466287, 2.407858618558647, 0, 500, 1, 6, 10, 0]
  - [6, 10, 2.0815555470263325, 2.5656675364011123, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.029119901390057, 2.583571891079504, 0, 700, 3, 6, 10, 0]
  - [8, 10, 2.026245769387166, 2.360580865350928, 0, 800, 3, 6, 10, 0]
  - [9, 10, 1.9479338067718794, 2.7183788839135654, 0, 900, 2, 6, 10, 0]
  - [10, 10, 2.3488161561288883, 2.4509649813340055, 0, 1000, 2, 6, 10, 0]
  - [11, 10, 2.7056128051511075, 2.9907182888182597, 0, 1100, 3, 6, 10, 0]
  - [12, 10, 2.7216621338014706, 2.8789847531009936, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 2.5130052528947275, 2.5523276442737743, 0, 1300, 2, 6, 10.01, 0.01]
  - [14, 10, 2.8235298670110183, 3.050820887894188, 0, 1400, 2, 6, 10, 0]
  - [15, 10, 2.746393372535177, 3.1504492455204867, 0, 1500, 2, 6, 10, 0]
  - [16, 10, 2.5563378383491737, 2.909850012277836, 0, 1600, 2, 6, 10, 0]
  - [17, 10, 2.7374258163120206, 2.95784308298775, 0, 1700, 2, 6, 10, 0]
  - [18, 10, 2.617829250314811, 2.7788274070495254, 0, 1800, 2, 6, 10, 0]
  - [19, 10, 3.0208703296437176, 3.2441350351592524, 0, 1900, 2, 6, 10, 0]
  - [20, 10, 2.6947986794638603, 3.3005409854714465, 0, 2000, 3, 6, 10, 0]
  - [21, 10, 2.493618174764011, 3.3622078900850814, 0, 2100, 3, 6, 10, 0]
  - [22, 10, 2.4118707473266534, 3.138850069063824, 0, 2200, 2, 6, 10, 0]
  - [23, 10, 2.5939570586441874, 2.9112591149064118, 0, 2300, 2, 6, 10, 0]
  - [24, 10, 2.239625592971826, 3.0409419020865633, 0, 2400, 2, 6, 10.01, 0.01]
  - [25, 10, 1.4970805221072732, 2.233027707338149, 0, 2500, 4, 6, 10, 0]
  - [26, 10, 1.6878954304409601, 2.398111795013517, 0, 2600, 4, 6, 10, 0]
  - [27, 10, 2.063205866078151, 2.969402530693481, 0, 2700, 4, 6, 10, 0]
  - [28, 10, 2.5112411757451176, 2.8440906950571985, 0, 2800, 3, 6, 10, 0]
  - [29, 10, 2.4365917084967323, 3.0797730928178093, 0, 2900, 3, 6, 10, 0]
  - [30, 10, 1.935194631144495, 2.7382445768132277, 0, 3000, 5, 6, 10, 0]
  - [31, 10, 2.118724780671573, 2.452534692043579, 0, 3100, 6, 6, 10, 0]
  - [32, 10, 2.45192377151972, 2.9039868283475068, 0, 3200, 5, 6, 10, 0]
  - [33, 10, 2.545348952661415, 2.818993979193725, 0, 3300, 6, 6, 10.01, 0.01]
  - [34, 10, 2.6562102412245356, 2.889087810224111, 0, 3400, 6, 6, 10, 0]
  - [35, 10, 2.3138578233680054, 2.6005942611570605, 0, 3500, 5, 6, 10, 0]
  - [36, 10, 3.0774999691830995, 3.1293441367795642, 0, 3600, 5, 6, 10, 0]
  - [37, 10, 2.3353945579307878, 2.920280776112054, 0, 3700, 5, 6, 10, 0]
  - [38, 10, 3.342221567669551, 3.443008169590221, 0, 3800, 4, 6, 10, 0]
  - [39, 10, 2.9474299456780706, 3.3938574805453747, 0, 3900, 4, 6, 10, 0]
  - [40, 10, 2.75151559200684, 3.3108229530018116, 0, 4000, 5, 6, 10, 0]
  - [41, 10, 2.5478509092220434, 3.079309168522236, 0, 4100, 3, 6, 10, 0]
  - [42, 10, 2.2175934803975847, 2.9056476790344097, 0, 4200, 5, 6, 10, 0]
  - [43, 10, 3.066861011648927, 2.903260619699514, 0, 4300, 3, 6, 10, 0]
  - [44, 10, 2.9401364589635146, 3.2850391992821844, 0, 4400, 2, 6, 10, 0]
  - [45, 10, 2.9528399767880114, 3.4115599975593005, 0, 4500, 3, 6, 10, 0]
  - [46, 10, 2.4074172349548473, 3.1646593979990745, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 3.123509674418115, 3.3541213420866174, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 2.8714855300474484, 3.4816502076227542, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 2.831076731330571, 3.284207145567092, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 2.56438289165904, 2.99967794202965, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 2.637103136490162, 3.073212153772457, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 2.9074075067072895, 3.3183610591681543, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 3.1716869859536003, 3.2967568135508913, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 2.613471182993936, 3.1242200534869804, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 2.748234667513295, 3.113189601621, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 3.302812066763999, 3.5141022749381534, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 3.2134849365157585, 3.515801184997574, 0, 5700, 2, 6, 10, 0]
  - [58, 10, 3.4190861574683193, 3.735858131538116, 0, 5800, 2, 6, 10, 0]
  - [59, 10, 3.040130450102418, 3.509836436271864, 0, 5900, 3, 6, 10.02, 0.02]
  - [60, 10, 3.1675353443333143, 3.378559034997638, 0, 6000, 2, 6, 10.01, 0.01]
  - [61, 10, 2.856908132730276, 3.2694255894661173, 0, 6100, 2, 6, 10, 0]
  - [62, 10, 3.449223578164681, 3.6253966793788885, 0, 6200, 2, 6, 10, 0]
  - [63, 10, 2.270979379754613, 3.0429125510958914, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 2.9669515903055905, 3.3516401199100123, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 2.739173661812422, 2.9651084883247982, 0, 6500, 2, 6, 10, 0]
  - [66, 10, 2.637887886371027, 3.2475152490309402, 0, 6600, 3, 6, 10, 0]
  - [67, 10, 2.6138588976983455, 2.9092582935917886, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 2.0523043479690086, 2.808684890425828, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 2.3046888681307633, 2.6198624863583055, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 3.190721870445028, 3.0927192967471147, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 2.3574977623771645, 3.016468837827035, 0, 7100, 2, 6, 10, 0]
  - [72, 10, 2.7465308134222552, 3.2073756781258576, 0, 7200, 2, 6, 10, 0]
  - [73, 10, 2.8839701124122, 3.180352850383567, 0, 7300, 2, 6, 10, 0]
  - [74, 10, 3.1102252076999006, 2.983448204602194, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 2.8686806700207206, 3.0882455873086823, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 3.2185391204741354, 3.043273736775196, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 2.8305233754902166, 3.2567083219010566, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 2.603201676687897, 2.959841912213827, 0, 7800, 1, 6, 10, 0]
  - [79, 10, 2.971481260074679, 3.489227874608999, 0, 7900, 1, 6, 10, 0]
  - [80, 10, 3.0077663307560663, 3.690352640211484, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 3.3893739831621117, 3.4528419566719677, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 3.0636706634722746, 3.495532057758731, 0, 8200, 1, 6, 10.01, 0.01]
  - [83, 10, 2.7766787976058906, 3.1878872824873343, 0, 8300, 1, 6, 10.03, 0.04]
  - [84, 10, 3.454736379214016, 3.670359595385686, 0, 8400, 1, 6, 9.98, 0.04]
  - [85, 10, 3.3934259460766105, 3.653801757065763, 0, 8500, 1, 6, 10, 0.03]
  - [86, 10, 3.8054995978563495, 3.7620939009417, 0, 8600, 1, 6, 10.12, 0.06]
  - [87, 10, 3.216955896989733, 3.807397083465056, 0, 8700, 1, 6, 10.06, 0.03]
  - [88, 10, 3.5656729228130115, 3.5898948671216577, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 2.6967503717389785, 2.9423259415443015, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 3.4772489006632696, 3.5228510629856933, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 2.7801906470627014, 3.339334752404132, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 3.114685155381474, 3.6699074425689004, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 3.0133312311300178, 3.361629775753453, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 2.735910717032094, 2.983935689456921, 0, 9400, 2, 6, 10, 0]
  - [95, 10, 1.8031786895010378, 2.6286014423373016, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 3.1251989934763627, 3.17303031433156, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 2.444127603176503, 3.01783916855811, 0, 9700, 2, 6, 10, 0]
  - [98, 10, 2.443594946787589, 3.2099487767599513, 0, 9800, 2, 6, 10, 0]
# checksum fnv1a64 e05c54b786bb3d21
