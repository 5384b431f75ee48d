taugait_checkpoint: 1
generation: 99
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

rng: 6514096824882627676 8999617300223040921 16826561164974223449 18342446264340760992 4060840631590811063 14781108368883149690 15306831299230459621 2892290030558900769 8847515704250189874 6834249789408596320 2795182195551983902 5419646420314472413 12555378863323028824 5207041497560731044 18412241264621739651 10404346645667184159 14926167109755856212 8416575056811239047 2916163763127348347 17080850632862850993 10991019680644010017 16131362231514026095 14187459703270277239 713634091713387691 2635726531606643682 3447722787106541370 8969167702580901721 3012334914746143980 10996911643491585179 16770826880825449162 18277900957274784005 943919342333000210 14575925665906376851 16441309779550317500 17462090826795452955 1635476134946104979 2481133406133501283 1393654979228879003 12530679294498656763 15179387434148370333 4320966145145816141 5587190975602143004 7771087827350350774 2086138247891831777 8072115758967826508 13238621467098216276 9729566006730706469 6066815781935056530 1926272359703480934 5928454779419513391 14221893941430382165 6529919748873481932 12464151918990094012 7261136110460435288 12776450310772398543 9034049283959250052 4941845779755898623 3686691493888735861 2281657776732837874 5469926902348766488 4339177898720796166 8569533284408285262 14254241523646269823 4306734863156818300 1655269197957262025 98278137621544133 16170723679701125801 16379360650232391814 15717961069613903537 5066373658651310191 4033867983072927375 7515970694024230585 11117698736272573367 17987629866601536690 2763510014075604857 4560629316833914889 6508293717929410331 2233304081440338042 8194888009915979330 17117388922193596211 18055020127519775121 15772643386025775037 12926414362915828277 15693801294262407108 2829510365640923357 7574948017334077399 3549393512602102979 9803766561112119003 6385305204631076666 7267536585783501520 5041716978973500847 8270702299610334474 11960729093535583071 7266953361965799699 3946924031118020824 17210218060563828308 4329619273480612303 12583680077759524160 7341578369699936156 1555045256809812386 6477611607192452238 664704985057048240 853687944560976748 9449164247716917949 3621857944184787101 13470929757669259904 7201991814691654944 7292264480477098348 12418147052043806758 2195217551280439823 2298179172931138066 15653086192677668453 15874427268361440130 17672090655667753100 1689314726405728034 4018264460560501016 33280973538927571 10365677749663019068 15302489071051141562 10762966315982853611 14996478957437956835 15500589536600591251 14155977649682048139 11029642955295561355 3793864541324133178 7991038217345831062 3851801113176424749 7493270585501659313 11178336278859709420 11257873465182261936 654489108509778638 4029751703607803479 3347728938959865304 8013084793390714426 2547747468630730358 5392250927057559227 13267837608183132961 2339110072340026183 4815713520939293720 15156577916196074941 15921157871430191321 1239247425796855753 15765735992929493332 2957533785513083790 13133816155844660072 8309940670721216917 6558380131514121825 6080801735491527689 5122574894227509618 3718887833642275087 18235330342883461191 6462360808456414751 1235873228800440222 10494441972828447137 15144946519122017436 3032678544696271368 11340345908251887248 2120194945066531738 8239306286704986978 10604992374907205647 18196506131852443457 12969019759591682137 14901897212563783404 15271475659040795261 7494248680639900917 15916571998661716401 17434289926735359898 651616463648054669 11312686539709270981 12634200087188763462 16426204486540384905 1724395342410616328 15314402133118020891 3033474006882877068 4069012229965657144 17726876077537540791 7611662003037712250 10352491690232391087 18153910864954241446 10933147588591429060 7748973754109306971 16536755906525679424 1752102364858663118 5943263485048220493 1729169709389839089 10972045101814088604 1458878395524816542 9863762343837704053 15630781293025502830 3056355996478906841 5804290407697889116 7604186125340698384 18403557213812108939 2798108106456289525 12304152094748746815 14442905751658848537 7258640979067780658 16231620673223859818 4269890026470411818 1168821999334380813 11516019984429505820 12609286572631544067 15471857467456254368 11794617569128252190 10343985213326758121 1322053979454660765 4478971101457679669 18036806765657307569 137928221365766602 18184927219908648834 5414050407728471615 12310606786206947983 2590720791940970985 14875944097243208322 14397640125091367517 11807713971664043294 12383345678464256436 16643643497043450664 14803080805977810044 9516775856377002861 9623810980141562361 10696131839586756285 8890799261015835977 111941693651183861 7070309002548001508 13013836048936077538 5717584078568567406 7309709011502904949 5356814722174267982 4436481620590766757 2419697708250478385 12949996604879177346 492111136417672523 6230533220565398361 16266880156287429951 15784195187331538920 13929998283110652438 2888459360232397511 4883679008448565977 7382745683067592396 13395566657916928236 13905462432955176636 9712023178373256716 3578600532254886850 10269843195212162084 12577971671375241579 13081741806725103144 12847461656051304638 14119433166821363275 12176417584243372514 11489329762016718105 18312634201944530700 5287614477909505093 5993775179176920397 6533776916594354524 1697515112649300839 13141584772073179772 7668166668246662456 4796543363317423441 2239972292305738384 18041511419893280257 14950056052952594284 722494129013905111 11784370489379540328 15032819800956428891 8914621467666318673 1976459928500173662 13064880091748169301 18294204931073057786 2234052611099756139 2133277173931260067 11746505316660536014 2809200217651670655 2963086447465738055 17258207384626710054 10646002904474488465 4671188170150701023 791739547451342892 18314601083575658257 15184175940132036829 8708139342182299712 4782652329131342035 7676035133993987166 8560638479645579870 14441613863768894540 907699310337653940 6829017038728544942 18063990669881414107 15718155407991242784 15237648374814578939 18358009687378945968 18061906541305396487 7515268823790154890 16758673357563659016 15742689696905345648 3134980674103408821 6328043666783139116 6425025195241841456 4582540316725453535 1919101541368618039 14280220621868686105 2467669974773186253 17442045494032083060 11145837509637025265 9302905468823058158 11690777313441677466 5598948287051358176 16547330098359019957 16561639487807644717 957647643200601011 5014881858255057824 1619177502238924838 241
next_genome_id: 10000
next_species_id: 133
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 12, 26], [9, 8, 21], [10, 8, 23], [11, 6, 25], [12, 7, 27], [13, 7, 29]]
  splits: [[1, 8, 10], [2, 7, 13], [3, 6, 11], [3, 8, 9], [4, 7, 12]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0675328850194431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7733231881593623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.998188708860937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1561822932383432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4085880962813564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3733145190642906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0150698092883246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5447971879016673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.060425934111881574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5398927499488826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5959815029437376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9631324654217555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024337712757514285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2665639305203211, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25048143319400906, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6779335397645984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0675328850194431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7733231881593623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.998188708860937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.315870340221947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4711817209645951, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3202588995324938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7571647553974256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6562285015937208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5447971879016673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.060425934111881574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5398927499488826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4396226710206953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9052637281717277, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11994106964679382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04771245917139072, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25048143319400906, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6779335397645984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0675328850194431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0478878326895242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.34912433912153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.315870340221947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042565066600417145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9970041636760594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6086571159468444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0150698092883246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36072441503716834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1602221796572421, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8252318400945235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8840199202265733, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9631324654217555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024337712757514285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2665639305203211, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25048143319400906, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6779335397645984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23988394172915095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0635559340429381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7448841942536968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.998188708860937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2667319076009627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18309459919797158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.543965385183981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0191224067351983, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5447971879016673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.060425934111881574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5398927499488826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5959815029437376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9631324654217555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024337712757514285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.212582915388273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25048143319400906, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13684652371818296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16858352207057248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.612834620251403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5015659740944172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1561822932383432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4085880962813564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9095313431518122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46131826493821576, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0150698092883246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5890837317574504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.060425934111881574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5398927499488826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5959815029437376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1412408108877624, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9631324654217555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024337712757514285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2665639305203211, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25048143319400906, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17217989033902856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3336813292512546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.184774168176333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.315870340221947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42896395067164356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3297223738349901, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.350979813124399, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5447971879016673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3335473139446271, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.239847978226727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5959815029437376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3098927284137254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024337712757514285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.018164981734137914, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.046171032407826995, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6779335397645984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0675328850194431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7733231881593623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.998188708860937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1561822932383432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4085880962813564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.544791822398578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0150698092883246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.025722043045744214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.060425934111881574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.239847978226727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30593951914441603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8786508005506987, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7898067476177177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024337712757514285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2665639305203211, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.046171032407826995, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30221198396001103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8184448125156122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7733231881593623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.998188708860937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4638250812605386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4085880962813564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3733145190642906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0150698092883246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5447971879016673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.060425934111881574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4574307095281471, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5959815029437376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19133560056652898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024337712757514285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2665639305203211, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25048143319400906, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6779335397645984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0675328850194431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.726642848553325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.998188708860937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1561822932383432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4085880962813564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.544791822398578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0150698092883246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5447971879016673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1602221796572421, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.239847978226727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9982909732566356, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7898067476177177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8106456394786269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2665639305203211, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.046171032407826995, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6779335397645984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8767946948712949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6261057253867564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.966607391854237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7885845909050044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4085880962813564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.544791822398578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4106593536141987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5447971879016673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3512417365989612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.239847978226727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8840199202265733, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7898067476177177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024337712757514285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16243909500321174, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.046171032407826995, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6779335397645984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0675328850194431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7187644112328548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8431664876534852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28508561482229394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44008185186685134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.544791822398578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5048468075799804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0873471516399795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2532891989884039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44965931718621144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.060425934111881574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5398927499488826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8840199202265733, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3429589885692605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3634365777234219, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.419187204177182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11043674710470303, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7215695747149755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9806991488063821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9983057071706538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.682328456747413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18846344755962308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4085880962813564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1057458968410947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0150698092883246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5447971879016673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.060425934111881574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5398927499488826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5959815029437376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9631324654217555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.32109143256947276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2665639305203211, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25048143319400906, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.649512340518953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7187644112328548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.998188708860937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17796245489688428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4085880962813564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.544791822398578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19056767037451716, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1287314925433116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11885260825147898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.060425934111881574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.239847978226727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5959815029437376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1768512286881543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024337712757514285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2665639305203211, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25048143319400906, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.136319228591257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0675328850194431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7187644112328548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.998188708860937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1561822932383432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4085880962813564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4609621818425405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3087871132499211, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0150698092883246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6152726118026968, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1602221796572421, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5398927499488826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5959815029437376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7898067476177177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3003915671737355, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14995147800885233, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25048143319400906, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08755318759720676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0675328850194431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07603198735365746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19173277330623928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.998188708860937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6086939774470784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4977920581288344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3733145190642906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1969246536467782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0150698092883246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5447971879016673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3920144591545738, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5398927499488826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0035225984763247453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2093178115075367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024337712757514285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2665639305203211, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25048143319400906, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2726893597011949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7785072311698664, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.804774012623932, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.998188708860937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1561822932383432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4085880962813564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8550064323813497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6757406970480997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47134233519232094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0150698092883246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5447971879016673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.060425934111881574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7407809058641819, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5959815029437376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8774211743386793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2675634320720826, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024337712757514285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09812150307904952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5022697565768977, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7811971735643035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8006323334374963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.290839416097991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2980091455678884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30483484561792507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0024292390341713044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9249090401709479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4423444914065253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8932742241883203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36417863173525955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7089095388953662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.713176982901849, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5186328066977617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7252792857641106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8558617870346943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1582710764643307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8470623120133818, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.790025179827248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.643274116319331, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.065560255238544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5300939624694379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47273561281616816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0024292390341713044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.50959214324848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8324921802575822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1388007503531923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.405638038319048, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8566664198780689, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3620510501585663, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1528101093146077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12417395970287831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7252792857641106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5032788887742208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5770709834017056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37780085884214165, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4768730275279567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8006323334374963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.290839416097991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2980091455678884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.049861610733911294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4117985642618067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6269825121558614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1388007503531923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8932742241883203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8566664198780689, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4306166084452517, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8960187982368315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5186328066977617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3390454311571056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49648540728266044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5543263436000703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7800823400757473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8470623120133818, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.16552733166004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5303432750208863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.290839416097991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5300939624694379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30483484561792507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0024292390341713044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.50959214324848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.270808723626403, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.264714351621645, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8932742241883203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36417863173525955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7089095388953662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.625880685874989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5186328066977617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5531489713676546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2471714178265008, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5543263436000703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1279517329098199, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7225497130937493, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.16552733166004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7832954003266095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.800565708384039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7110936933558505, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31883766002752123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3846740344905535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.50959214324848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0022558880801788, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8932742241883203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.539257039103697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8254386409675492, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1528101093146077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43748877507725714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7252792857641106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19921509106972615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7700739673839533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0374251564293933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15815066837879999, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.128256999853285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5303432750208863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1217237368313524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5801069708744648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.049861610733911294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1768767796581856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6597589651354063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.270808723626403, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1388007503531923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8932742241883203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.539257039103697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7089095388953662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1528101093146077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29714670327356074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7252792857641106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21195942863940725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5543263436000703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1279517329098199, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2995231310431382, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7811971735643035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8006323334374963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5547088813149231, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2980091455678884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5783201039039849, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6414507587039173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9249090401709479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7990871565431361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4423444914065253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6778405187183396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36417863173525955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7749953421675928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.713176982901849, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5367504388197526, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6177536637733706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5842283297029424, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8558617870346943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7428927365659852, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8922690901075434, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.790025179827248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.643274116319331, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.800565708384039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5801069708744648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47273561281616816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.026983671034293805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.50959214324848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1388007503531923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.405638038319048, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8566664198780689, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7089095388953662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1528101093146077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5186328066977617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7252792857641106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7700739673839533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0374251564293933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05013848108368313, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.16552733166004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7832954003266095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.800565708384039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5801069708744648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7759138632083186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3846740344905535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.50959214324848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1388007503531923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8932742241883203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4700170858413018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7089095388953662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1528101093146077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29714670327356074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7516122868021701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7700739673839533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5450076277935487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.232153583126264, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7811971735643035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8006323334374963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9260808191003338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2980091455678884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30483484561792507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3846740344905535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9355868543111097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6179902850126546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19452957048190483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9686304912563257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36417863173525955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2955050250155504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0082711470260874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29714670327356074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0019815794450295243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3267391523406804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.8558617870346943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8104026886907698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.738628484782275, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.066879717519393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.643274116319331, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.800565708384039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5300939624694379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5783201039039849, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40765204263967436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.326981742942222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4813834508715165, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8445198743716122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4335751664114673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3620510501585663, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.02444698276924906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5186328066977617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7252792857641106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14622601777148866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5032788887742208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1582710764643307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.168043011714805, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21501160920243623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20211268716485675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.053582218847218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0142130620919017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6145493489590748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05396012221755986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4577981328030436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1077443491412504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.807620641519511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8393194141214766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.698611417483811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8181061298070444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4281397880154483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5737651595090529, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41197153081431503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17911443291584656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5022549068961903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2747428063447712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9205893043424651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20879497225979649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01507271287889661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.053582218847218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0142130620919017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.566418946450152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.053841914402256344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.604519855256941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6256698720549075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.807620641519511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8393194141214766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9821009614148746, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8181061298070444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11425169068229879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18366308324966557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1741656207454731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.25899725075031127, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4871279292401065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.39390464130618, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9205893043424651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20879497225979649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3993615239421747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.86175172407143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0142130620919017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.566418946450152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36769461237207973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.303246124470178, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6256698720549075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.841474162009786, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8393194141214766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.698611417483811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8181061298070444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0869692183115642, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2920237115061736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41197153081431503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.25899725075031127, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4871279292401065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7407272978701183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21501160920243623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20211268716485675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.053582218847218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0142130620919017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6145493489590748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05396012221755986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4577981328030436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1077443491412504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.807620641519511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8393194141214766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.698611417483811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8181061298070444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4281397880154483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.604166029910483, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41197153081431503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19201813407149243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4871279292401065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.141202063549452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21501160920243623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20211268716485675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.053582218847218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.861696462324738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3312380928213792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3489951503807592, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4577981328030436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0308157586493771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.324424161376235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8393194141214766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.698611417483811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2539208978761742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4281397880154483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5737651595090529, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07007743098904645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6262785046548947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.216581853161507, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2747428063447712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5475512991641023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20879497225979649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3993615239421747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.053582218847218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0142130620919017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13719946080348966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04276905578100433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2232372908668454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2387447612353268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.807620641519511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8393194141214766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37362406812792925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8181061298070444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4281397880154483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8764618014839922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2357118401397358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17911443291584656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22134959122233044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2747428063447712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21501160920243623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20211268716485675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.7985770000638865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0142130620919017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6145493489590748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.466714607598932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9431685798797536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1077443491412504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.807620641519511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8393194141214766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.698611417483811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.600149311918793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4281397880154483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5737651595090529, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41197153081431503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17911443291584656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5022549068961903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2747428063447712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21501160920243623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7680809915991749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.731785497339936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0142130620919017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.498237731114916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05396012221755986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9874577525292496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1077443491412504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.807620641519511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8393194141214766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.698611417483811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8181061298070444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0993486495824643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5737651595090529, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.028325652534784584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17911443291584656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5022549068961903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2747428063447712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09959690927070841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20211268716485675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.623220251740231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5502410866643315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6145493489590748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3475986058084667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4577981328030436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1077443491412504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.807620641519511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3677875174421784, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.698611417483811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8181061298070444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4281397880154483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5737651595090529, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41197153081431503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13587588504562606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5022549068961903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.069231074886121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9205893043424651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21501160920243623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31971667877529253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.053582218847218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0142130620919017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6145493489590748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05396012221755986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.604519855256941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.424507092540467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.807620641519511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8171044032838608, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.698611417483811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8181061298070444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4281397880154483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5737651595090529, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41197153081431503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6076052557703548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5022549068961903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0717353347385283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9205893043424651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35276593320844907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3993615239421747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.053582218847218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0142130620919017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6145493489590748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.053841914402256344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.604519855256941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1077443491412504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.807620641519511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.058376814325207915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.698611417483811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8181061298070444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4281397880154483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5737651595090529, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41197153081431503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17911443291584656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4871279292401065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2747428063447712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0403256176207942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6105415937019203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1308365523659845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.172730429102645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0142130620919017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.566418946450152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.053841914402256344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.604519855256941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6256698720549075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8526662590770213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5964426286427411, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.698611417483811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.000276606497132, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4281397880154483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9059931959170127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41197153081431503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5241684293360722, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4871279292401065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.39390464130618, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2665410744564645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0228632534181177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43351906851965905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.193190674163606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.490734662556172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22082254915152588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.5487954726230955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5198628615010087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4864603537054525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0350084428615243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5925684624631151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.50207790144924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8931063546119716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.73427872294493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9231675887868849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9787853014489607, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2665410744564645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0228632534181177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21583989657896271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.192927307619801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.734953921242684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22082254915152588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.317255600031199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.8080341154469455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6752412936010743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04341312472190577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6715662750242477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7296865469089004, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.50207790144924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.613814489413339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.73427872294493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9231675887868849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7606628544996168, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1916517154841373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8223028575858536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7947854261644596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.842577570074361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.641997661160858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10153185769895123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.348663986369531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.317255600031199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.028042860864772, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34001015258870393, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04341312472190577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9143880168570664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7296865469089004, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7321402907164913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.50207790144924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8931063546119716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.73427872294493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9231675887868849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7606628544996168, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9975803367031988, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0228632534181177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21583989657896271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.410194750936539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22082254915152588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8521943743085716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.317255600031199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.748650258130964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34001015258870393, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6885474022613978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0151778124544717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7296865469089004, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.50207790144924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8931063546119716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.73427872294493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8927082987687843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7606628544996168, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7217817561834174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0228632534181177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43351906851965905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.578754556125981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.210740712566645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26249621907497156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1569696090318886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.384994932273591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2042064185524403, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4864603537054525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0350084428615243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11923728542654388, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06576093816039147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8931063546119716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3618601457317916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9231675887868849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5855487192921827, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2665410744564645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0228632534181177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9434263473900568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.410194750936539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.6688601004395265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22082254915152588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0017426488378738, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.317255600031199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.8080341154469455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08162685215942672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04341312472190577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0151778124544717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7296865469089004, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2969583628220285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.50207790144924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8931063546119716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6273355766188953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9231675887868849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7606628544996168, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2665410744564645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0228632534181177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43351906851965905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.193190674163606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.490734662556172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0483360542066866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.592159720775316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.858202791762246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5198628615010087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4864603537054525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0350084428615243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5925684624631151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9597061297850993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8931063546119716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3424660619062334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9231675887868849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9787853014489607, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2665410744564645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5940708422451504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43351906851965905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.410194750936539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.641997661160858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7174909411888519, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.063484731113605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.5487954726230955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1716327340823454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4864603537054525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0350084428615243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7296865469089004, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7457847619500597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8570499177538395, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8931063546119716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.73427872294493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5320830873543434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9787853014489607, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3876365029050508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8260888075530851, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43351906851965905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6630450162008565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.490734662556172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22082254915152588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.5487954726230955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5198628615010087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4864603537054525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0350084428615243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5925684624631151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.50207790144924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8931063546119716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.73427872294493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9231675887868849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9787853014489607, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9891396489300646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0933286200638277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34516035607472484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.410194750936539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.641997661160858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22082254915152588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2896986343419754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2380774091651614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.317255600031199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.8080341154469455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0790590450319932, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04341312472190577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0151778124544717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7296865469089004, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.50207790144924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.42224706382904703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4044699577816342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9231675887868849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7606628544996168, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34224315639293995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9329338405159069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5524380512568883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08127909456202631, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2846218669345166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15572662219670053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1857133934262407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9237175574013292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0496136051441685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9613915066571512, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5527202479711522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.335275455053411, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7788210660562218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1831172588595179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9165823227935321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.599387569820133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40044975578708747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6010600795605101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31962428140221805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.267213658005019, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41538671560429347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6746438597361508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6641460865755526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6087237176393422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1800440825112606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6821883328542799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5861429485899948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9341577081072631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0496136051441685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.448631112211046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5527202479711522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6795662545667509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28425043284619783, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1831172588595179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9165823227935321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3260991236145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40044975578708747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2150240761638051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7342911879515861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.267213658005019, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10247500562914197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3278389088985012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8952377823552211, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6370098119676352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2469350277522626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6821883328542799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1715594430562808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9237175574013292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.837471773613321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9613915066571512, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5527202479711522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.335275455053411, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7788210660562218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8996393438729904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9165823227935321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3260991236145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40044975578708747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0759958037122028, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6404766135378218, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.582630127151259, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34224315639293995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6746438597361508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.164961244318482, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6087237176393422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2469350277522626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1305019829276025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1715594430562808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1361606757347398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0496136051441685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9613915066571512, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5527202479711522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6795662545667509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7788210660562218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1831172588595179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.383434796596474, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3260991236145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40044975578708747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2150240761638051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7342911879515861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.267213658005019, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34224315639293995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9329338405159069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5524380512568883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08127909456202631, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.238372796414484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15572662219670053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1857133934262407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9237175574013292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0496136051441685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9883644593276353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5527202479711522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.335275455053411, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7804504959283605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1831172588595179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0584744443467011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.612793807816367, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7305264475675575, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24672007905460874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31962428140221805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3816631084533757, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.025064481410943695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9329338405159069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5524380512568883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9484763084698906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5978168241289046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3970813024217338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1715594430562808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9341577081072631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33678968640402274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9613915066571512, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5527202479711522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0604260769234872, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7788210660562218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1831172588595179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9165823227935321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.599387569820133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40044975578708747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8554576422085658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31962428140221805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.267213658005019, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36020995283124363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6746438597361508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8339582526858367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6087237176393422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.641943573929718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6821883328542799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1652320770845968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9341577081072631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0496136051441685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.062987108105006, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5527202479711522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9060056442211373, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.214780981403891, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1831172588595179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.026900068457829662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3260991236145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40044975578708747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2150240761638051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7342911879515861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.951751549212974, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.556287533647191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2350920081616375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9236030729581189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.564294731433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2647545032316372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5720382616700752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8371499046061501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3922248276139375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39422069670977583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39401858538564216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2922354619067233, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.1554326225558027, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3419617564604782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6945387787144552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19689197755428067, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010122597043452197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4805154892208885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1446391456108256, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.556287533647191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2350920081616375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9236030729581189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.0019444358529315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2647545032316372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5720382616700752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1409895874311853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3922248276139375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.172073659357065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39401858538564216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.086855531971807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2922354619067233, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5489691774371066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3419617564604782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8350691434230177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28416385417704626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010122597043452197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4805154892208885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5357214730070057, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.556287533647191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2350920081616375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6122660237398494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.564294731433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2647545032316372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5720382616700752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8371499046061501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37145063758282015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39422069670977583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39401858538564216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2922354619067233, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.311835509852973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3419617564604782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6945387787144552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8598557161222936, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010122597043452197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3879300209307333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1543420321157218, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.165962012018408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19504282868133793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4417667746599721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.415560291860863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.599587555676282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5720382616700752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8371499046061501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.431268503227077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4681457667340292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39401858538564216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2922354619067233, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.1554326225558027, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4414726544792241, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.059807673649958815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5070311139147923, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19689197755428067, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4793345208347701, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4805154892208885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1446391456108256, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.556287533647191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2350920081616375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9236030729581189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.417547991486949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2647545032316372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0310565239890979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6530926312507654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.431268503227077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6156469670350144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46796122918933936, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03736747394470344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.1554326225558027, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3419617564604782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8444745324109757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4528507386861147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19689197755428067, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7680778893744304, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4652689021304868, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1446391456108256, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.556287533647191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2350920081616375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3421695669453468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.417547991486949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.593893144598875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3926577692691733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6530926312507654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.431268503227077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4681457667340292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7004503646225296, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5560170943189422, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03736747394470344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6490794016016541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5534872190136848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4528507386861147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5807595738686522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02398785271890659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4652689021304868, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1446391456108256, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.556287533647191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4288411823859547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.484393036544533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.417547991486949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.593893144598875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5720382616700752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6530926312507654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.431268503227077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4681457667340292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5171276676395631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03736747394470344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.316862281719722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3419617564604782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4528507386861147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2339374304143074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02398785271890659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.386063194110344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8830868446484078, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.556287533647191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2912398903328602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9236030729581189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.564294731433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6152944727640894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0310565239890979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2544639969859177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3922248276139375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5576230139464103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39401858538564216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2922354619067233, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.321123946274662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3777272659925204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6945387787144552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19689197755428067, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1003959790271434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.059733465812279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1446391456108256, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.01588324117356177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2350920081616375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8776856323224994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.417547991486949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.593893144598875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5720382616700752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6530926312507654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.431268503227077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8753551365553756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5171276676395631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2771599172955577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.316862281719722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3419617564604782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4528507386861147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8408870703510889, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02398785271890659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4652689021304868, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1446391456108256, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.556287533647191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9767205661901497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9236030729581189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.564294731433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.593893144598875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0310565239890979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6530926312507654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.386829418126333, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4681457667340292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5171276676395631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2922354619067233, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4386611377461826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3419617564604782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6170764898445313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6124288276149168, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6920961704746984, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4805154892208885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1446391456108256, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.023874222698523018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2350920081616375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7229014919687997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.417547991486949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.593893144598875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06268603761395442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14919738575605956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7570791211701129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8181933068046181, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3978884732606104, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03736747394470344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.316862281719722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36819885816484943, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.01368557296390871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5807595738686522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02398785271890659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4652689021304868, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1446391456108256, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.556287533647191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2350920081616375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8776856323224994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.417547991486949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.593893144598875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5720382616700752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6530926312507654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.431268503227077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.564836389687592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5171276676395631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8813911050432808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4458904087876513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8258536423094767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3419617564604782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4528507386861147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5807595738686522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06603775518436834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4652689021304868, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1446391456108256, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.556287533647191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0550234895131914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9236030729581189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.564294731433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2647545032316372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8118606265076513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1513997149060726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6202896357572093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39422069670977583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6039145750707733, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2922354619067233, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.1554326225558027, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3419617564604782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6945387787144552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19689197755428067, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010122597043452197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4805154892208885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1446391456108256, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.556287533647191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5023906005058547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8776856323224994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.417547991486949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.593893144598875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5720382616700752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6530926312507654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.431268503227077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4681457667340292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15376280781664026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.348335597573482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03736747394470344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.423793423819485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3419617564604782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43715050653089826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4528507386861147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5807595738686522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15967957285344714, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4652689021304868, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5577526199241707, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2352343845658607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6838880867332262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.84818113589851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4855094821845546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7792899684785348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.295564897566294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.80895015152583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15097069319940315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5198628615010087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568306913196223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.352060320912214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.228680751770506, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.349089705803657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2945131603189205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7447496530397144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.664908450457852, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9747066526772215, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.138277072267059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8160219624945624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.84818113589851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4855094821845546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3288337456537471, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.295564897566294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7340078982736629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5545321870550279, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.017622573077664683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568306913196223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.980094833352238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.228680751770506, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.349089705803657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2945131603189205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.09559163312727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.664908450457852, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9747066526772215, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2352343845658607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8083357909847473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7032187831119816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4855094821845546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7792899684785348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04828421439210007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6717236955337542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1934688934426343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15097069319940315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5198628615010087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7742303173758825, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -5.999586959600629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.177087720358781, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2708084749356436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2945131603189205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2114470344696446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.664908450457852, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8029145383203478, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5099248654659272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.138277072267059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7751894599045879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6765067326588037, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4855094821845546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6082489416168686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33503832546209283, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.80895015152583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5545321870550279, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.017622573077664683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7746898467329103, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0212349531605465, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.06939907253073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.177087720358781, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.349089705803657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2945131603189205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8836835412146352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.664908450457852, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5566946416823937, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5097824019747039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4417291465497106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8160219624945624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.262573527698201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0849492184019311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2775536241787996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04828421439210007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5505821399187987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15097069319940315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48327811153640554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7966281260783412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.06939907253073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.177087720358781, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.555409293160672, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6418550087690926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7447496530397144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.072751167607257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9747066526772215, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5175963617217583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.171239697019734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6838880867332262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.84818113589851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0849492184019311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9238254821438197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.295564897566294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.80895015152583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5318544839534908, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6494202966831667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.05669598683669019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0212349531605465, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.06939907253073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.177087720358781, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5090901625128268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2945131603189205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7447496530397144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.664908450457852, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9747066526772215, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8129156075423802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6838880867332262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1085880037304583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4855094821845546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7792899684785348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.295564897566294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1934688934426343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15097069319940315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5198628615010087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7635428628743932, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32150876212510293, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.06939907253073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4591719715675696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.349089705803657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2945131603189205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7447496530397144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.664908450457852, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9747066526772215, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2352343845658607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6483098929908669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.516804690976063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1523070393387005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1343398991449587, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04828421439210007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1610999283218515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21446730874010872, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5198628615010087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0212349531605465, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.0097319935834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7004090575372421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.349089705803657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8045966458538263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1470849692670517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.2908343942860805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9747066526772215, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.708122293743234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2352343845658607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47067974289731673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.84818113589851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0849492184019311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9238254821438197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4648966959439533, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.80895015152583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15097069319940315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4451422235633724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0212349531605465, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.06939907253073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.177087720358781, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5090901625128268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2945131603189205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7447496530397144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.456013460319098, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3344449429908938, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.129553680441991, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.138277072267059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.504099020232537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.84818113589851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4855094821845546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7792899684785348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7472799684453693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.80895015152583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8541340462264826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05422857165310896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568306913196223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.06939907253073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0987013189572348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.349089705803657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2945131603189205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15587572789546789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.664908450457852, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.267164115991629, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9172222397016516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9493315245508687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9837597960120299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.68555056973925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.169554818106117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.284239719896437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4080658412020624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0035069631734632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6691437165306158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05716656341290849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8009921947612773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6007956906938767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4684884435713208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.6238892367160656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7355031412043365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6899077772592794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4054190881415606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3929669138415925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0174732368291783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5185392449411095, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9172222397016516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3212685280668905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9837597960120299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.791978160488113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.169554818106117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.489681068039065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4148253083115527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5902648134996568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6691437165306158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05716656341290849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8009921947612773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4206003947764517, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4684884435713208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -7.656540625769075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7355031412043365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6899077772592794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4054190881415606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3929669138415925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0174732368291783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14635030036352076, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9172222397016516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.238496277576155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7309073459126667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.859235519629635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4855326309002925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.284239719896437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4080658412020624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5902648134996568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6691437165306158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4965872157328719, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8009921947612773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6356365235201497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2607718324223173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.6238892367160656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.511763909230461, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6899077772592794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4054190881415606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3929669138415925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.359155276858806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5185392449411095, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9172222397016516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21049773524010162, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9837597960120299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.558431342154121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.197581377874633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.284239719896437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4080658412020624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0035069631734632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6691437165306158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05716656341290849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8009921947612773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29331371420978464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4684884435713208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.6238892367160656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7355031412043365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6899077772592794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4054190881415606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3929669138415925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0174732368291783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4580176537762101, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9172222397016516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.238496277576155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9837597960120299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.013113566947598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8515986421033386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7486710411122077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4091413646127706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5902648134996568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6691437165306158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05716656341290849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8009921947612773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3838655022710703, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4689924721147218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.6238892367160656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7649331928223266, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6899077772592794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.792536669208094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3929669138415925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0174732368291783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.041089533561234, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9172222397016516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9688988486521586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.390542490714792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.859235519629635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.169554818106117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.284239719896437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4080658412020624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7805526195960953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6691437165306158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05716656341290849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0709782624860633, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6007956906938767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2342916575593519, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.6238892367160656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7355031412043365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6899077772592794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4054190881415606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3929669138415925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0174732368291783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1697171020516962, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9172222397016516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.238496277576155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9837597960120299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.5286806557122565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9027018602897225, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.284239719896437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8331594108362121, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0035069631734632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6691437165306158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05716656341290849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8009921947612773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6007956906938767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5053643458102925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.6238892367160656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7355031412043365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6899077772592794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3681221980192527, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3929669138415925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0174732368291783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5185392449411095, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9172222397016516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9493315245508687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.398283486883134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.963053987584033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.169554818106117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.284239719896437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4080658412020624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4522881688351427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.223077929074629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24104171804666713, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2876631629626877, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9462016152898818, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4684884435713208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.6238892367160656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7355031412043365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6899077772592794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4054190881415606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8530761848625207, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0174732368291783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5185392449411095, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9172222397016516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.238496277576155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9837597960120299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.859235519629635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.169554818106117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9790129892825166, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4080658412020624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6001913487605336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6691437165306158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0708558370194759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8009921947612773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.313575507115098, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7297018984712572, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.6238892367160656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7355031412043365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4856372320749054, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4054190881415606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8270009152074953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.006031700510559901, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37718970632781, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9172222397016516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5980059865641372, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8814457188938388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.859235519629635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5606479346297264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.284239719896437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4080658412020624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5799953542096365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6691437165306158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9695427874109177, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2837985511007016, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7203091744553836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09244167309684426, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -6.6238892367160656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3414069346399247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3925083793004032, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4054190881415606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6713401499841294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0174732368291783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5185392449411095, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.745847388587558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9493315245508687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9837597960120299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.5102910274538885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.169554818106117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8616609917614788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4080658412020624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5478047186588262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7171442419580053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05716656341290849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8009921947612773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6007956906938767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4684884435713208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -7.042619980647932, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5491752443816993, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6899077772592794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4054190881415606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3929669138415925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18302682274643378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5185392449411095, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25412564950748195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.010198135105758399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.168260894679931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.193190674163606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9377908254000775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24073760185236143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3143047503418557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.185804787081397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5270620369084927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37917540713401066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.75970431954447, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.628239194615477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0899242031324126, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8373298335411263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7600908783721814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1733705547294928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.450007958101576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7462207146725621, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7926821337971086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.010198135105758399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.168260894679931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.193190674163606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7941682542451245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3883364582921548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.185804787081397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5270620369084927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37917540713401066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.094133441233688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8341447249745415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.01173544676873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.515398838122106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1733705547294928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.450007958101576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7462207146725621, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7926821337971086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.010198135105758399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.168260894679931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.193190674163606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9377908254000775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24073760185236143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09786363880897075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.202671503687286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2790458206510813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37917540713401066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9158947851501185, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6643039907030551, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06110055998680397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8214547402139988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1733705547294928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1361849793603946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7462207146725621, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7926821337971086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.010198135105758399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.168260894679931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.193190674163606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20356465508996846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0308487177597716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.217110055243496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5270620369084927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37917540713401066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.094133441233688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.628239194615477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8373298335411263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.78695831042139, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1733705547294928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.450007958101576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.048162913542553, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7926821337971086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06343831735794254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6765830792235936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5464866228728282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9377908254000775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24073760185236143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.021975445962706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.84903635094423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5270620369084927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37917540713401066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.094133441233688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.628239194615477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6690130890509618, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8373298335411263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7600908783721814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5947875159461705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.450007958101576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7462207146725621, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9148445038811727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.010198135105758399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.168260894679931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.193190674163606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9377908254000775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25776533889666176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.290106349714427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.185804787081397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8002009919123652, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37917540713401066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.094133441233688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8800088570974283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.606290017163331, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3282037977860899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.322569368108486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.450007958101576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7462207146725621, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.461830430570747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.010198135105758399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6101723093938443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.193190674163606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9377908254000775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24073760185236143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1991048572357088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.555900543362541, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.185804787081397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5199399113978941, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37917540713401066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.094133441233688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3764931600046516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8373298335411263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0612308598609681, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1733705547294928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.450007958101576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7462207146725621, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7926821337971086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.010198135105758399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.168260894679931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5529596448535448, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5265480474475082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25492005827084846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9214557599834876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.542569063192721, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5270620369084927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37917540713401066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.094133441233688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.628239194615477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0845951555406783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8373298335411263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7600908783721814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.983419368162891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.450007958101576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7462207146725621, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7926821337971086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.010198135105758399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7352214196639264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.42886501497796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9377908254000775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24073760185236143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.185804787081397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5270620369084927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.48462393152072863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.094133441233688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.42560663315148006, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8373298335411263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7600908783721814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.016264291637390155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.450007958101576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7462207146725621, enabled: true}
species:
  - id: 19
    best_fitness: 10
    last_improved: 27
    created: 10
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915]
    representative:
      id: 9802
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7116848672976281, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5505864876498809, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2784444701586084, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.7733231881593623, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.8748445270908265, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1561822932383432, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4085880962813564, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3733145190642906, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.302265290927037, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8176561264265163, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.39487287197788146, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5447971879016673, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.060425934111881574, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.712881996650352, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5959815029437376, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5869511050000487, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.9631324654217555, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8394832919824604, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2665639305203211, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9112233834129029, enabled: true}
  - id: 99
    best_fitness: 10
    last_improved: 91
    created: 75
    members: [9916, 9918, 9919, 9920, 9922, 9925]
    representative:
      id: 9812
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.7811971735643035, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8006323334374963, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6781394870173834, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2980091455678884, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5783201039039849, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.0024292390341713044, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.9249090401709479, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.4423444914065253, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.8932742241883203, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.36417863173525955, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7749953421675928, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.713176982901849, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5367504388197526, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6177536637733706, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5842283297029424, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.8558617870346943, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1582710764643307, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.168043011714805, enabled: true}
  - id: 110
    best_fitness: 10
    last_improved: 88
    created: 82
    members: [9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938]
    representative:
      id: 9820
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3369118405604564, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7894802194185326, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.549326104711154, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.819875492517674, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0142130620919017, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6145493489590748, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.05396012221755986, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.604519855256941, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.03979002855177205, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.807620641519511, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8393194141214766, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2066482691423142, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.8181061298070444, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.418771633140558, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2920237115061736, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.945842211605765, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.17911443291584656, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.756506104525938, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.880217055677299, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.320135423267164, enabled: true}
  - id: 111
    best_fitness: 9.701990395002735
    last_improved: 88
    created: 83
    members: [9939, 9940, 9941, 9943, 9944, 9945, 9946, 9947, 9948]
    representative:
      id: 9827
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2665410744564645, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.0228632534181177, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.3709131612297628, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.193190674163606, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 5.490734662556172, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4532878620654015, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.057536278051573575, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -4.5487954726230955, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5198628615010087, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4864603537054525, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.0350084428615243, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5925684624631151, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.7509887042231298, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.50207790144924, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8931063546119716, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.73427872294493, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9231675887868849, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.8423075739047734, enabled: true}
  - id: 116
    best_fitness: 10
    last_improved: 96
    created: 86
    members: [9949, 9950, 9951, 9952, 9953, 9954, 9955]
    representative:
      id: 9833
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6967992850410974, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9329338405159069, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.43889124678811636, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.11133709629214716, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.2846218669345166, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.15572662219670053, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.1857133934262407, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9341577081072631, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.237471547758127, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.6422377339312826, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.5527202479711522, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.335275455053411, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.034922537875845094, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.09116176431951142, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9165823227935321, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.599387569820133, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.40044975578708747, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6010600795605101, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7342911879515861, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.267213658005019, enabled: true}
  - id: 119
    best_fitness: 10
    last_improved: 88
    created: 86
    members: [9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969]
    representative:
      id: 9843
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.556287533647191, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.2350920081616375, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9236030729581189, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.564294731433, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2647545032316372, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.39655658545222106, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.5177262649024479, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.9478092747170375, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.398461123516905, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.39401858538564216, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0028972581839914, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2922354619067233, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.1554326225558027, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3419617564604782, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.22481825449867165, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.6945387787144552, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.19689197755428067, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.010122597043452197, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.7223321400714908, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1446391456108256, enabled: true}
  - id: 120
    best_fitness: 10
    last_improved: 89
    created: 88
    members: [9970, 9971, 9972, 9973, 9975, 9976, 9978, 9979]
    representative:
      id: 9852
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.41315520711126, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8340806539757739, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3629740004123796, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 5.2479711254473616, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.09016384381493281, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5375502577132327, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6559799405846545, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0511556101318984, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4898679753786428, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.18907463189423335, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.33075342511985784, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.228200426341721, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.11459227076760126, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -5.897565880242012, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.177087720358781, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.349089705803657, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.19769230836784424, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.68595596668773, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.447277763430252, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.40957912707262545, enabled: true}
  - id: 121
    best_fitness: 9.943291698102222
    last_improved: 96
    created: 88
    members: [9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990]
    representative:
      id: 9857
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.9172222397016516, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.238496277576155, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9837597960120299, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.859235519629635, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.169554818106117, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.284239719896437, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4080658412020624, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5902648134996568, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.6691437165306158, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.05716656341290849, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8009921947612773, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6007956906938767, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.4689924721147218, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -6.6238892367160656, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.7355031412043365, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.6899077772592794, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4054190881415606, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3929669138415925, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0174732368291783, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5185392449411095, enabled: true}
  - id: 127
    best_fitness: 6.813454696683523
    last_improved: 97
    created: 97
    members: [9917, 9921, 9923, 9924, 9926]
    representative:
      id: 9862
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 4.16552733166004, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0519682403709636, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1820500302450823, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.408502339899032, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.049861610733911294, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.0024292390341713044, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.50959214324848, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.10569822307717347, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7208103562205783, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8683368781762875, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.8932742241883203, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8566664198780689, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5932184354180048, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.04255025995691253, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.49860420143574813, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7252792857641106, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.27229065436079525, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5543263436000703, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1582710764643307, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.232153583126264, enabled: true}
  - id: 128
    best_fitness: 4.230054582360036
    last_improved: 98
    created: 97
    members: [9942, 9991, 9992, 9993, 9994, 9996, 9997, 9998, 9999]
    representative:
      id: 9878
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1602786508348246, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.3995882721974805, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.168260894679931, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.472438061537476, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9377908254000775, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.22082254915152588, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.287600672873506, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9734113798757364, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5270620369084927, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4864603537054525, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.5084718123972312, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9949345715214851, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.5664872610127012, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.50207790144924, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8931063546119716, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.73427872294493, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1093113982961809, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.5455402977650974, enabled: true}
  - id: 131
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9974, 9977]
    representative:
      id: 9974
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5097824019747039, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4417291465497106, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8160219624945624, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.262573527698201, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0849492184019311, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2775536241787996, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.04828421439210007, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.458259073349535, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.5505821399187987, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.15097069319940315, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.48327811153640554, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.547819713625251, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.7966281260783412, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -6.06939907253073, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.177087720358781, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.555409293160672, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6418550087690926, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7447496530397144, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.072751167607257, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.9747066526772215, enabled: true}
  - id: 132
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9995]
    representative:
      id: 9995
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.7926821337971086, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.06343831735794254, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6765830792235936, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5464866228728282, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9377908254000775, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.24073760185236143, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.0792774913449095, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.021975445962706, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.19166203615011104, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.84903635094423, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5270620369084927, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.37917540713401066, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.094133441233688, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.628239194615477, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6690130890509618, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8373298335411263, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7600908783721814, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5947875159461705, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.450007958101576, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.7462207146725621, enabled: true}
champion:
  fitness: 10
  generation: 5
  genome:
    id: 510
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8072080523879885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.90090095088797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.566069669073225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2491300547120745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05447998324143366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.219719483035049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4822526796328501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5327215845262518, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9156251295949625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.011894076346491533, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.02554574078522187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.405409983893847, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6066628088271169, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7344433119447558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6618985883646342, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17952675483484037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2401837535324128, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06687760427638986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2389712956925874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9481048057416066, enabled: true}
history:
  - [0, 1.8976778849083873, 0.01906133642371126, 0.18880994147763647, 0, 34, 5, 6, 20, 0]
  - [1, 6.374785533866013, 0.19400086062875346, 0.7866185585177174, 0, 157, 4, 6, 20, 0]
  - [2, 8.001312485762368, 0.4606271678174357, 1.2385354646125966, 0, 234, 5, 6, 20, 0]
  - [3, 9.15619154183741, 0.9055777492969743, 1.7418135470197176, 0, 346, 8, 6, 20, 0]
  - [4, 9.15619154183741, 1.4421374276298646, 2.054918020379991, 0, 400, 6, 6, 20, 0]
  - [5, 10, 1.5907950767792647, 2.285767953520665, 0, 510, 5, 6, 20, 0]
  - [6, 10, 2.115984480715195, 2.722905837670603, 0, 654, 5, 6, 20, 0]
  - [7, 10, 1.8386212799701231, 2.7485623257457332, 0, 738, 6, 6, 20, 0]
  - [8, 10, 1.8898338170950553, 2.4158872177415347, 0, 858, 8, 6, 20, 0]
  - [9, 10, 1.6378188654936543, 2.62571276562549, 0, 950, 7, 6, 20, 0]
  - [10, 10, 2.7622394836380453, 3.1835333127083913, 0, 1028, 9, 6, 20, 0]
  - [11, 10, 2.598457170470395, 2.9979610916247355, 0, 1100, 7, 6, 20, 0]
  - [12, 10, 2.8740657618274708, 3.2559403497147947, 0, 1200, 10, 6, 20, 0]
  - [13, 10, 2.550384528776913, 2.9232595373608965, 0, 1311, 9, 6, 20, 0]
  - [14, 10, 2.7517423550781035, 3.1750400592849157, 0, 1409, 9, 6, 20, 0]
  - [15, 10, 3.2068908539018492, 3.6184076592166448, 0, 1512, 10, 6, 20.01, 0.01]
  - [16, 10, 3.571888815014647, 3.619496821751519, 0, 1607, 10, 6, 20, 0]
  - [17, 10, 3.270699355785485, 3.548138167165381, 0, 1704, 11, 6, 20, 0]
  - [18, 10, 3.1802685326991327, 3.8370605121974486, 0, 1800, 9, 6, 20, 0]
  - [19, 10, 3.8224616325730607, 3.57307697696575, 0, 1900, 11, 6, 20, 0]
  - [20, 10, 3.2766687655633926, 3.6697976069718212, 0, 2001, 9, 6, 20, 0]
  - [21, 10, 3.571136392543498, 3.816374687161991, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 3.6278310525367674, 3.6637724952485877, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 3.902953883138331, 3.6727280732710716, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 3.2545904577288622, 3.4561477372802436, 0, 2400, 9, 6, 20, 0]
  - [25, 10, 3.455589720520268, 3.59888792212755, 0, 2500, 9, 6, 20, 0]
  - [26, 10, 3.0887836090954077, 3.413755446290466, 0, 2600, 8, 6, 20, 0]
  - [27, 10, 3.3440166573963945, 3.78187118131898, 0, 2700, 6, 6, 20, 0]
  - [28, 10, 3.4630023079400947, 3.6791465048875103, 0, 2800, 7, 6, 20, 0]
  - [29, 10, 3.103803426358985, 3.6528739974199977, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 3.1369641464626996, 3.6489813867599508, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 3.224309206329547, 3.661933111982268, 0, 3100, 8, 6, 20, 0]
  - [32, 10, 3.217843728121998, 3.558187015143341, 0, 3200, 9, 6, 20, 0]
  - [33, 10, 3.8881361418957554, 3.893374175707148, 0, 3300, 9, 6, 20, 0]
  - [34, 10, 3.1753849084989385, 3.5486445550252292, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 2.809774808737864, 3.5776240228701965, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 2.8941451128339093, 3.3503702692159494, 0, 3600, 8, 6, 20, 0]
  - [37, 10, 3.148043535945706, 3.356661393198459, 0, 3700, 8, 6, 20, 0]
  - [38, 10, 3.999357497953371, 3.9652957071848887, 0, 3800, 7, 6, 20, 0]
  - [39, 10, 3.2185043631987607, 3.718082492530841, 0, 3900, 6, 6, 20, 0]
  - [40, 10, 3.855700956605578, 3.8872299200210785, 0, 4000, 6, 6, 20, 0]
  - [41, 10, 3.3066770061688646, 3.6577009182144957, 0, 4100, 7, 6, 20.01, 0.01]
  - [42, 10, 3.451717031268359, 3.7539642954016976, 0, 4200, 7, 6, 20.03, 0.04]
  - [43, 10, 3.787437314142888, 3.853652442411476, 0, 4300, 7, 6, 19.94, 0]
  - [44, 10, 3.7780233509553796, 3.984240537865422, 0, 4400, 7, 6, 19.98, 0]
  - [45, 10, 3.8986474395333794, 3.9981050280120036, 0, 4500, 7, 6, 20, 0]
  - [46, 10, 3.849620256136194, 4.014779543063099, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 3.0798885971411094, 3.589963318849801, 0, 4700, 9, 6, 20, 0]
  - [48, 10, 3.736337549112709, 3.6164073257152687, 0, 4800, 9, 6, 20, 0]
  - [49, 10, 3.547868688396682, 3.813230504954876, 0, 4900, 10, 6, 20.01, 0.01]
  - [50, 10, 3.2912555312794116, 3.730118979981358, 0, 5000, 11, 6, 20, 0]
  - [51, 10, 3.401948920229975, 3.6497695194301927, 0, 5100, 10, 6, 20, 0]
  - [52, 10, 3.41912369701005, 3.4868290727941846, 0, 5200, 7, 6, 20, 0]
  - [53, 10, 3.6742326026374674, 3.9232740685754726, 0, 5300, 7, 6, 20, 0]
  - [54, 10, 3.044167226506118, 3.6704132041615267, 0, 5400, 5, 6, 20, 0]
  - [55, 10, 3.072216757346669, 3.8043624937982408, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 3.1597678975385923, 3.4974797481937436, 0, 5600, 6, 6, 20, 0]
  - [57, 10, 3.215279721905781, 3.4226460436119273, 0, 5700, 6, 6, 20, 0]
  - [58, 10, 2.967138692070163, 3.4144849334703173, 0, 5800, 6, 6, 20, 0]
  - [59, 10, 3.254731037807895, 3.382091342692622, 0, 5900, 7, 6, 20.01, 0.01]
  - [60, 10, 2.631398932035122, 3.205785596509529, 0, 6000, 7, 6, 20, 0]
  - [61, 10, 3.071899057529484, 3.396819526005446, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 3.2216587327062065, 3.6381955022384314, 0, 6200, 10, 6, 20, 0]
  - [63, 10, 3.647175064370836, 3.437153696470852, 0, 6300, 9, 6, 20, 0]
  - [64, 10, 3.9459004520756458, 3.7679575281535387, 0, 6400, 9, 6, 20, 0]
  - [65, 10, 3.655852520116621, 3.801681213857606, 0, 6500, 10, 6, 20, 0]
  - [66, 10, 4.067927506562679, 3.859322674333001, 0, 6600, 9, 6, 20, 0]
  - [67, 10, 3.188137401912348, 3.497905809150455, 0, 6700, 9, 6, 20, 0]
  - [68, 10, 2.461334272213197, 3.306924355638893, 0, 6800, 10, 6, 20, 0]
  - [69, 10, 2.6449637029820434, 3.1165433786290104, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 3.645247274105613, 3.516388268476134, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 3.209908618752912, 3.5789361289584756, 0, 7100, 8, 6, 20, 0]
  - [72, 10, 3.6501141919483944, 3.7278216810767972, 0, 7200, 8, 6, 20, 0]
  - [73, 10, 3.0952531600222364, 3.4969103210570567, 0, 7300, 8, 6, 20, 0]
  - [74, 10, 3.0262921522489936, 3.292848677887972, 0, 7400, 9, 6, 20, 0]
  - [75, 10, 2.6407514694967036, 3.3761095277779476, 0, 7500, 9, 6, 20, 0]
  - [76, 10, 3.0469420687423714, 3.4136662326947382, 0, 7600, 9, 6, 20, 0]
  - [77, 10, 2.681566735116807, 3.3314045391236196, 0, 7700, 10, 6, 20, 0]
  - [78, 10, 2.6213863921463987, 3.3285378859244825, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 2.8257776231093654, 3.2784270054638935, 0, 7900, 9, 6, 20.01, 0.01]
  - [80, 10, 3.0033919388781567, 3.084132003276702, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 3.040364439124594, 3.3792110362808248, 0, 8100, 7, 6, 20, 0]
  - [82, 10, 3.0001577253756597, 3.352422305693063, 0, 8200, 7, 6, 20, 0]
  - [83, 10, 2.691928427368004, 3.4082559367999967, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 3.4281414791130227, 3.4555826013233206, 0, 8400, 8, 6, 20, 0]
  - [85, 10, 2.639254261679448, 3.2586548136576106, 0, 8500, 8, 6, 20, 0]
  - [86, 10, 3.7767037368799365, 3.6922427836669605, 0, 8600, 12, 6, 20, 0]
  - [87, 10, 2.9313908635879784, 3.5266982353539493, 0, 8700, 11, 6, 20, 0]
  - [88, 10, 3.5076946334799453, 3.955464888225318, 0, 8800, 11, 6, 20, 0]
  - [89, 10, 3.7658422144899113, 3.833824252782956, 0, 8900, 12, 6, 20, 0]
  - [90, 10, 4.378256162619204, 3.9492990778883597, 0, 9000, 13, 6, 20, 0]
  - [91, 10, 5.086221517935058, 3.8355804712913093, 0, 9100, 13, 6, 20, 0]
  - [92, 10, 4.370665343228668, 3.7573223855464155, 0, 9200, 13, 6, 20, 0]
  - [93, 10, 4.332598590747078, 3.892043598787961, 0, 9300, 11, 6, 20, 0]
  - [94, 10, 3.4111378272777126, 3.698215594022276, 0, 9400, 10, 6, 20, 0]
  - [95, 10, 4.231981506993941, 3.946584021798782, 0, 9500, 11, 6, 20, 0]
  - [96, 10, 3.0473940264581705, 3.7400749503291526, 0, 9600, 10, 6, 20, 0]
  - [97, 10, 3.368553043083342, 3.700439514214221, 0, 9700, 13, 6, 20, 0]
  - [98, 10, 3.7012860329116797, 3.8351413101065543, 0, 9800, 10, 6, 20, 0]
# checksum fnv1a64 f68d205f21dbd7e1
