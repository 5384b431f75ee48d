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

rng: 1451541494981705640 11015819952277022745 1639385682920556093 5398008862340334199 13062488905022403851 6072922097285776807 17929070884357273744 16860064851522888784 9539191417631285733 10557496957418342869 5399369136608668312 11181583467992972261 16996567577438746594 17837758507514478476 919041815579569224 1498730364404620571 317975232338776781 13794815111193373461 16473639457656297407 12652761090914547468 4333015474496845667 10257345384094275386 10598042032067258402 4869299921324944021 18086930804715942764 5434485636879807010 1299527650937674602 11529533344653491104 10468214646309237342 1092131641495940025 7390196145403229211 1719912293524078372 10237825580616816739 13232445011847064816 9210215533965338534 10886410674639967932 14337303498251905776 1725613380729302131 1530283189356595049 6849073955856766124 9559465465606543797 10774368200941511484 11097448421748459289 15430647860544103252 8924908709215913196 6237176664557861594 2724702871802209290 9332918815494650132 1802064503916160649 15176553003495104586 12251053203383411044 11272332929056279107 14538633552847637968 15407780587917290825 15394606279955573533 2595395980070329964 13642005343055900679 16858051376750142685 14372556202949791244 13042622853990899840 7731087943906745592 1101463221482387465 6639133295172478043 18052674453684986006 3939717758565187064 683075335327176695 9937373062594944136 6436261539280873834 16586049262016881684 2177237332205687424 7136032056089847579 12137739816085642632 6056399679923213400 14548802461753494384 12009993585127248148 4609083161528933252 2508184644065972742 3976078417206948250 1534695576612319723 4541304286834239743 10873740453811812195 18311668061458088101 7504603108583241168 9720480916449698309 11099193822206411205 1944048792730177407 8057400158620642574 1299376603050601401 5309766980644458105 15220955493223364242 2723706691905678309 7261389368792851105 18217946490089500595 9304407880466076699 6016946163757784078 634362891226667139 4324380771487714651 1697102038438063238 15475428680687632687 4903197242717342590 558886001171157284 7532856646067172246 3441151967141016125 1816608363179341874 2010650045349196940 18237481837210747012 12759372714934055394 127237845385460963 17199978534750491972 1782475217623659636 8172437455347321819 12850921691593478483 11637966463091168778 13824416523608228555 5398006994407163177 17347103036448853221 3982796905352042359 12040962029228412700 16523748558134986756 14645933446173387795 14474261758275600213 15245396915113531101 7794313892764724908 1887453263521025214 16942768796149906153 10454441885665822162 4321500284015207220 6133238575910806711 15929378858046627073 4860142242259042114 9052933180903728162 12269904899971504869 17553503348992207358 15933936463302540337 1250639806999291955 13375408946040529176 2900093761088453272 18122961321284504210 14509006020066484871 9836969348657124212 7970121619348776550 16165557811475279214 11282606966606431938 17096439799865532780 11126383180745061165 2753574023371390987 18194555662115648687 3336244150107350897 12123753409603020732 5722504102540929166 875461658882241824 11929553792427101456 12125033780901310117 15692951691629157144 13217674923054853292 13710741358298020315 12931408531402075706 12694964815706573488 7902432120326873459 17756411591338571867 11011174833895786394 9304938796588770636 2902633061224095296 18117017996562645011 13556357104065713646 151757395275645872 16297878500199672239 16782894471204598832 17015315960450439427 1443814378815069313 2881798451508805789 18118060862837066475 542113643167444338 17852906571838997015 3350889338415589538 4985685033389462305 5715891891255587228 2865749125955755429 883559162395548692 3741523258943348453 9423611485221736354 1975848880488826627 14947521717307989911 12582899521039455499 14201664296107544959 16125843145864635523 14899356969458765223 2489614253727691684 1530796174049936840 3379179425045141078 16170937302619697897 764815517822999546 15447027774971568644 8623135314175747673 9614412583731265517 5582708857213613397 7452024799401869843 6821551808152513227 2275524029250510941 17153689798178064368 6202512701179052 11650736253735316586 14408229403623465106 3722116718903251590 9973528260062769958 12143930289969571740 1710275485942870767 14502078909381552431 1246149509570325261 3245505480031386361 6320669018757587236 11628203777259912060 10734071494381445903 5722890930553653986 2517317312742173021 9457848268132915743 14526077679667433676 5277624824306385186 13766349037879323918 2105330205961784617 2363235339641293485 7983400062888684778 964107689365195212 8291009109795444473 14513111098674983591 9620755293585686645 10019422258368752328 2166638317851256456 16034349075617576685 3405138877722414417 10824066422830273375 2343901865845402757 4295917530025496685 9452545184383159501 10200046343219525459 11793677058543071521 17950870072769824117 9462146006923962919 2964045119922272781 18382471571795167619 2056339159944405415 3148347197180621783 6756793960848875123 7143155796970860450 8153539458658467490 15701701336542639091 13917055032788118528 155778335687563979 16569787408971993364 1628078088154138874 17605386940666574405 15420931450211595537 7761547824183701694 317962214339377806 17318252163401619698 3913589323052716477 8038406622137188853 9903001197907542127 2770570430245273119 11013460259712562526 7958564668334360484 17956996169969225438 8349268755629105418 3741545822189941790 2429038626468724548 783681113826548329 15456692171588276227 4753898237953575651 8889065133089919114 14484127783274322737 16092841970254841940 110392965394323001 6059179742665204669 15116436014145029937 15764538172766600298 13686302271228641854 1875250220349087904 4335268452995022246 13103828458755131592 17751671565266993396 14666961281479445281 2886914472217063815 4234684302089410039 16362144275811005388 3790785129503393622 11081240969740722947 9309427626376485042 16997873549961806768 202673422161729162 5251309895801742756 10082924788468712090 18006498025678909008 3298717253767639979 18388325117754559651 3238456060637992712 2374981867554864265 2904932555574588032 18250112149108668251 16556394715242258830 2477946088862883339 6033052262516858855 3746451635169178217 4960621474280336503 1450155299326438954 13310419261732386628 5134151992538277929 9618044803942306280 1660804967384328653 18013441054555189705 2872386175917939070 11443758623547671895 12104912813069428239 114
next_genome_id: 10000
next_species_id: 185
threshold: 6
innovations:
  next_node: 13
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [0, 12, 29], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 26], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 27], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 22], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 8, 21], [10, 6, 28], [10, 7, 23], [10, 8, 31], [11, 6, 25], [12, 8, 30]]
  splits: [[0, 6, 11], [0, 8, 12], [3, 7, 10], [4, 8, 9]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6039723759213482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.402096887992013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0763652469637575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5531992539468795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3015859914541534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2610139539274274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06893507601238136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0107757342623205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9493703802872326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4024909606928736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.808854209177756, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3186425263552364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5488482855884693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.749917413682912, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.198566375499188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.4532674356992662, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9641121573329873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7968109886882586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19809584251094603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0763652469637575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1189629516585808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9014046328947376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3006238856488648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0004464856619186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2033007808657048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5451694763845087, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3070137752839116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.9580698401899257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35085818843982475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5488482855884693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9890473993819013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8316626134742635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9490061603991962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1406194927584266, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.4532674356992662, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6039723759213482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7968109886882586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0763652469637575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2391442823347332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3015859914541534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.259017532767692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31455635979973584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0107757342623205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9493703802872326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5242662145749245, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.475344235465276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3186425263552364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8620294242005295, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.749917413682912, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0139468698356509, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.336878987918779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.892303141587438, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.4532674356992662, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6039723759213482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.402096887992013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.755180112221816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5531992539468795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3015859914541534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2610139539274274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4980255565945656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.340219966182646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2018136984908665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4024909606928736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.197787952781392, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3186425263552364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5488482855884693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.778242755171448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.749917413682912, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.198566375499188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.4532674356992662, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6039723759213482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.402096887992013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35996543543532056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3979279437594303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6529608675973958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01680118196875735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7711913010763887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4099848693050549, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1286741544242895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9493703802872326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34262525311314507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.475344235465276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0285163245373807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5488482855884693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08196601308301059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.749917413682912, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.198566375499188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4108116743030752, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3975413657322986, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.595625207023476, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6039723759213482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7968109886882586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4248610405537034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2391442823347332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9014046328947376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3006238856488648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31455635979973584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9623847913085686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9084139196703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0959987165636809, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.475344235465276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.120918958274303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.587118094615133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8067665804341165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4105736326231666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.152243623992582, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.27824337303524294, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4881027154175865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.402096887992013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14737971392471194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2391442823347332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9014046328947376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.093348627621928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31455635979973584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2033007808657048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9084139196703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0959987165636809, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.475344235465276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8599275291715822, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.13706932062768, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9739395908325055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.451656507822884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13124228651435765, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4392492151339058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.595625207023476, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0578381249847952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7968109886882586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0763652469637575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2391442823347332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6545204247056509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3465958192409304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3626524840474101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2033007808657048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2522026913272324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.290817575184868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.787897614713951, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47277699745641555, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9970841044283167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13799912975397555, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6709413700390083, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024137460354723528, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4679632662706616, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0479902892513673, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.21860179955354786, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.4532674356992662, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47692142761730394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7968109886882586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22916514182854125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0763652469637575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5531992539468795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3015859914541534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7524162509058527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3626524840474101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0107757342623205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9493703802872326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4024909606928736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.808854209177756, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3186425263552364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6227928400366576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3860935176710047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1055294182139854, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9297753233184842, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9490061603991962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.4532674356992662, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9641121573329873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.402096887992013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.925160081493307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6378061906810512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9014046328947376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3006238856488648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31455635979973584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45828148050961104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5451694763845087, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3070137752839116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.479206051857971, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2588588801654232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.587118094615133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.073822718192397, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9490061603991962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1307761377316818, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.8600317523663992, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.4611359087421695, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09009258759759364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.402096887992013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0763652469637575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2391442823347332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6048222337414078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3006238856488648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31455635979973584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0107757342623205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5451694763845087, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18354122548197405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.475344235465276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.671216126996387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0192985188469876, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2353174347007803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9991727455174693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.198566375499188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1652302346351608, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.6263185006066974, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.10728859946375358, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6039723759213482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.402096887992013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22068916634105284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2780378248501525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5531992539468795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3015859914541534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2610139539274274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06893507601238136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0107757342623205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2863335132101, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17796025886944705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.808854209177756, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3186425263552364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5538516729552536, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.228788591888652, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.198566375499188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.494563860754191, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.0967538411425766, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.19526897638809604, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6039723759213482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4772249303650288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5436406452053462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0763652469637575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2391442823347332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8474204733672792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3006238856488648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5794172648200066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2033007808657048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2419141510236464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.167965587895671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.475344235465276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8325015651207386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5488482855884693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5723132151758927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.926905696550017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.198566375499188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.42929960674766066, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9641121573329873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.402096887992013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0522456536863789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3979279437594303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2391442823347332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9014046328947376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3006238856488648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0244705659851166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.313106327166817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3361891622043025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0959987165636809, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.475344235465276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9035464778577396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.4924694916487375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0818735365964085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.073822718192397, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9490061603991962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9880792364863688, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.188306813020739, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0578381249847952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5030995974950043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8640902442095899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0763652469637575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2391442823347332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6545204247056509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4877254469501415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3626524840474101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11334041916909943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.002899690317702208, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.290817575184868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.086063430907943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7746682954552773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7969955637311514, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2794320436646194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9490061603991962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.137562444435342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8845631432390832, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.016698696241309263, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.4532674356992662, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11325383844475223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.402096887992013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26182588760638237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0763652469637575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2391442823347332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7060783608889305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3006238856488648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20322913551975275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0629200863652977, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9084139196703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9675671611704053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.808854209177756, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9035464778577396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5488482855884693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08999277651155035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.438618284312533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.07252554854812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.9518351270852738, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.2096155675776585, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9641121573329873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.402096887992013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3979279437594303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2391442823347332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9014046328947376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3006238856488648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2770657459443721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0107757342623205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5451694763845087, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34423035346384834, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.475344235465276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0285163245373807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5488482855884693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0209890292622825, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14348332262388008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.073822718192397, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13124228651435765, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1406194927584266, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.595625207023476, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6039723759213482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7968109886882586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4000615954539137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2391442823347332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.016044010462571, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3006238856488648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10889543565321136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2033007808657048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9084139196703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6870491773766443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.660025933696543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.658698226222346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8614095999381126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4105736326231666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9490061603991962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.4530923095771433, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0880153198886136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7968109886882586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0763652469637575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2391442823347332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3015859914541534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5454117283546753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6676308623016621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2033007808657048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18952013305846327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.290817575184868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.787897614713951, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7746682954552773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6227928400366576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6709413700390083, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2475219972825282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.0014548118900226, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0578381249847952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7968109886882586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0763652469637575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4452996733822756, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6545204247056509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5454117283546753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3626524840474101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2033007808657048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2522026913272324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.290817575184868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.787897614713951, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.426798951665284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.587118094615133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4105736326231666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9490061603991962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.4532674356992662, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03495746153413071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.50552833337833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5081019097258889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112116704303347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9891664753235336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.945094728479509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3437195199013219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.650217425694047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.058884988328441745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.494503320969187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9446153379214425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.647633917167362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09524528014910681, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.4500248761452033, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8604251758315262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2773534321374602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6007267973589787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.16013036353399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4336228341038346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.445832273580765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3730769137988428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2216326445963266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6825550162940437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8593407772102781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6228888730208817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5962634351330545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8615159530707777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4399786282182303, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.460961417220353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2471944385794669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23517204242456113, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.412079090857458, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.243985988103384, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.540202959264716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03495746153413071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7629207008092349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10984648961142307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112116704303347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7451471174039614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.945094728479509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3437195199013219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.650217425694047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.058884988328441745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.494503320969187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3819257345107605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.647633917167362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09524528014910681, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.4500248761452033, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7478046923020528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7506489690967482, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.16013036353399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3837909518252092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0850258291070785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46450760337846697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9891664753235336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9386254424058516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0099686405018369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5962634351330545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3207965180210791, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.854526905422936, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6050774058640319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.460961417220353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0215263182237577, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09524528014910681, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.4500248761452033, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.243985988103384, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4225674685602732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2773534321374602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6007267973589787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.16013036353399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3837909518252092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.518267268506626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3806227526608109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2216326445963266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4096464423003408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.180128250723829, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8593407772102781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0099686405018369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5962634351330545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1480900521420008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.224098881024428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.460961417220353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8767999006953135, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43160791412776434, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.845322813019789, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.243985988103384, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6869169337087313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1185406876772028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03495746153413071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7798729886151212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3837909518252092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12015082849654768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1962489846867714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7860953310930718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.945094728479509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0099686405018369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2857327110016137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.058884988328441745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8615159530707777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7040908381596095, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5092717723823401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09770734129351766, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.545296713713024, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.243985988103384, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2773534321374602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6007267973589787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.16013036353399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.031135409317702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9853579588760242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46450760337846697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2216326445963266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2170489971594476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8593407772102781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0099686405018369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9864419980561283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8615159530707777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.224098881024428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5084199226560773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2471944385794669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43160791412776434, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.8910641500575243, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.243985988103384, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03495746153413071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.16013036353399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3837909518252092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6923877495205981, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.733914082174864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8593407772102781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3437195199013219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3938989349230937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9704518907430566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.494503320969187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.460961417220353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2471944385794669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43160791412776434, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.845322813019789, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6056777071140291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6007267973589787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.50552833337833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9326757026996679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1837241567600416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46450760337846697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0538700085766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7855286240941113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.165157699772811, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8593407772102781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5909569906646066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.446364144682085, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.494503320969187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9856748053157838, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.480731038911908, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2471944385794669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3066151496066175, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.2582253511423076, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.768951773068151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6007267973589787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2859837806183414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5081019097258889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112116704303347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2216326445963266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7401663737372854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.945094728479509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.518968870295984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.650217425694047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.058884988328441745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8615159530707777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.698592902149752, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9446153379214425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1200701527975698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09524528014910681, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.845322813019789, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2773534321374602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6007267973589787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.50552833337833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3837909518252092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9853579588760242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112116704303347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9891664753235336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6257113145704195, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.945094728479509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0099686405018369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6070931353759104, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.494503320969187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.889562457319193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.460961417220353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.647633917167362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09524528014910681, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.845322813019789, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.3976381676779812, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03495746153413071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.50552833337833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5081019097258889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46450760337846697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8702651749703483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5262112750960406, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.945094728479509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0099686405018369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.650217425694047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1933929950670192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.460961417220353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.498922331672941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09524528014910681, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.4500248761452033, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5716867725619688, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8421169186537605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3837909518252092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6925484915205536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5995724478024926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8514151409421196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25950328455994004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.945094728479509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5729640244323341, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.341045013178733, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.058884988328441745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8615159530707777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.460961417220353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.505092669689799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09524528014910681, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.4500248761452033, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.8990046964207238, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2773534321374602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6007267973589787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9663547828890504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3837909518252092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9853579588760242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46450760337846697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2216326445963266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2907405598191788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3208258971021495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.766758818559021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8593407772102781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0099686405018369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4467851736047188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6609381625448913, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.224098881024428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9923951380671996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2471944385794669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43160791412776434, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.845322813019789, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.243985988103384, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9006952930865713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07807739797540394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7015592787602776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5081019097258889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9853579588760242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46450760337846697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2438381344272704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8593407772102781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3437195199013219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5962634351330545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.058884988328441745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.494503320969187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2693448366917286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.647633917167362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09524528014910681, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.7737296525888806, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.243985988103384, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03495746153413071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.50552833337833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5081019097258889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112116704303347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9891664753235336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.326018657061164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.945094728479509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3437195199013219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.650217425694047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5818953615053166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.494503320969187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2953135520416144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.647633917167362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09524528014910681, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.2039056402069193, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24714270000301097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.080470982622329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3837909518252092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1610078759766227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46450760337846697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9951963325451996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09748553722318815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9988053603160358, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8593407772102781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0099686405018369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.650217425694047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5303130654481978, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4763869010903743, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.460961417220353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2471944385794669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3509381423843587, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.845322813019789, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38153004855710665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.50552833337833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5081019097258889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112116704303347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9891664753235336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.945094728479509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3437195199013219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.650217425694047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.058884988328441745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.494503320969187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9446153379214425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5111788582601378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09524528014910681, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.4500248761452033, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5134122693300334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.50552833337833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5081019097258889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112116704303347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9891664753235336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4928284238663482, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.401448840322443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0341768244753196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5676798169127624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.058884988328441745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.494503320969187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9446153379214425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.647633917167362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.763422675695264, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.4500248761452033, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.295407881275007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5000033272349912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7490136570273827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9853579588760242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24024408813796685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.900166785217935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5234387773053126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8542105334599559, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33475145881790086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3076794883024228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19069926521895053, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1519048599952497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.002197859246815259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.348446411665226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0066081735889494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.064722727867518, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2499229098705796, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.8446828000588291, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0459663335591816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1774114099365733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4225885236777749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2663998397389276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23524631893946435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7597139787645135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2262523755593246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5127624558885162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.192739821363759, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1830561893479388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2553133940935039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8354712047427513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9469513805825982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1549031502101816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6061440188380374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9309060225308208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14441692631734604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5800616507002314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2171954061338535, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.761279361005194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6458363203248605, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0992646437605254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.348446411665226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.78889307796305, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.064722727867518, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7199736829738776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.036543239246869086, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.8446828000588291, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.16671358327768, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5009392444901173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6354966258461872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.004590586856244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23524631893946435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7597139787645135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8407850239520946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.646498323514839, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5078822891327923, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7654392385855704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0738440293191225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1833883673547274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.004590586856244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1919361840797205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7936708253038565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8407850239520946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22761359895299327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1453613570094463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22977826265505774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.016171851691515263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.00481792469453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3882360903377697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6354966258461872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.082612641029682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.004590586856244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23524631893946435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7597139787645135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8407850239520946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.646498323514839, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10934260095671394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4257775739149157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07770355381117744, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1830561893479388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5000033272349912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8354712047427513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9469513805825982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9079284441908642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.633716601667154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0897221390230967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15277634981821608, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33475145881790086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2171954061338535, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.761279361005194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.306121405631989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11495176462211454, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9669557068040253, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0066081735889494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.064722727867518, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9740806262040016, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25728117323069555, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.2700464067401298, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -4.0293941749179165, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.00481792469453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5217041867245669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9853579588760242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24024408813796685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0058670288107407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7418311205586776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7078729778104236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45226218607048085, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1519048599952497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.002197859246815259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20740751376403266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0066081735889494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.762431421821406, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3436160720716125, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.8446828000588291, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2709243950596214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.00481792469453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5000033272349912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6354966258461872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3024156829786295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9163462961758233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9079284441908642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7597139787645135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7813534524918422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15277634981821608, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9718677769219302, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1827558005352885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08583632483944795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3589252772699187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.064722727867518, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6649936350968179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16374581548997258, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.8446828000588291, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.16671358327768, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.035375094930883755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4093629129554344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6354966258461872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.004590586856244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0021041125817169437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7597139787645135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.293051943447674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.646498323514839, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32865178082341484, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.00481792469453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6354966258461872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.279901101458662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.004590586856244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23524631893946435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7157611619759994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8407850239520946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0964380145117022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.794140045447765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.295407881275007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4017925373731218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6354966258461872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6290012649260839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9853579588760242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.728242092748268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8132753174219858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7535518243536812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8542105334599559, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5703079800131035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3076794883024228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19069926521895053, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1519048599952497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06503033702096847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0066081735889494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.064722727867518, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8367007459002475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2499229098705796, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.32855439049388957, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -2.269731970464642, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41618004064628167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1830561893479388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5000033272349912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7847732728877214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9469513805825982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9079284441908642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5276178338982263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6854617035392682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15277634981821608, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33475145881790086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2171954061338535, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3128686683881912, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8464283671410024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3601692616510327, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.348446411665226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5132139948739141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.064722727867518, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7199736829738776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8970227304579006, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.8446828000588291, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.16671358327768, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.673022251133997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5000033272349912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7490136570273827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9853579588760242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9079284441908642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.900166785217935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.400698177970188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8542105334599559, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33475145881790086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2171954061338535, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.761279361005194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.306121405631989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.002197859246815259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.348446411665226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0066081735889494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0593705602892602, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2499229098705796, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.8446828000588291, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.020006129611852552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.295407881275007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5000033272349912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7490136570273827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.00661960684815921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9853579588760242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24024408813796685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.900166785217935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5234387773053126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8542105334599559, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9985358513450504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3076794883024228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19069926521895053, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1519048599952497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.002197859246815259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7585999175820743, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0066081735889494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.381343686049859, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7262044046542004, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2499229098705796, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.6026212253061375, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8023929895749023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.00481792469453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3037562702565799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6354966258461872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1799737773612082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23524631893946435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8083158089728046, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8407850239520946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0898887305590008, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2571336816643828, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14730838816929692, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.39522171037477316, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.548731063477481, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.00481792469453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6354966258461872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.004590586856244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23524631893946435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9730525464819495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9546704496850376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.646498323514839, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8545116923639653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19176707280547645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1080849278828233, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.20002157778127, enabled: true}
      - {innovation: 31, source: 10, target: 8, weight: 0.8007920741255861, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3198380724251884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5000033272349912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7908646392504677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2951907861811733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24024408813796685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.900166785217935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.914268543285112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8542105334599559, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33475145881790086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3076794883024228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.354446995559876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4492757800818268, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3863538158738894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.348446411665226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0066081735889494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.064722727867518, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2499229098705796, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.8446828000588291, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.900103235941571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10666622189809763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6354966258461872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.39643289596511, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.737171156256341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9079284441908642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9002895622103366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6854617035392682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15277634981821608, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5358600868538899, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2357900428281257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.761279361005194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.390635266153214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3626791663725264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.93026156158695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.33957184186240863, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25728117323069555, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.8446828000588291, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.8881830773880854, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38491182767779974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.067525313435896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23464876566261883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.477393864337949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8953899955616988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2914664899995656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0595863763434603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02557284185465747, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33143406223601124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03886418528709967, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8920047429518105, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.506181214916248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7506449759398856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42528270001750645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.067525313435896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3189639699553575, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19202560871599825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.873231015245266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207282791010131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5159416138977864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.138048808040157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3642705859925483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.15448984017588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3554876374262894, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5408987654949873, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33143406223601124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2073005897385544, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.0013394767917303, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8894837121118635, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4266965606684274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42528270001750645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8457343085239386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32289121895190565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.873231015245266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.477393864337949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.087697648220622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5159416138977864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5168313678532424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.15448984017588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3490086496549054, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3984824821807147, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03886418528709967, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8894837121118635, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48443734391012006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38491182767779974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.067525313435896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45026936876909684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22677589214393357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6260501177630666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.440612414500859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.477393864337949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0395942536079905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.092584640491596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.32684899664229183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7872971575609493, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09454881248537583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7544976305290212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33143406223601124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2994678166520293, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -1.0731270055517712, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.386100631816196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.699654326596152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42528270001750645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.067525313435896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.596162055545617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40104302168812334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.873231015245266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.087697648220622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5159416138977864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7210308363321443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.891707508628375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.174082671736712, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.622201995187618, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04113700303555176, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.6692818448865228, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -1.0982591345853276, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38491182767779974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.067525313435896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45026936876909684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22677589214393357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23464876566261883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.477393864337949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0395942536079905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2914664899995656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.32684899664229183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.677899007278426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3194667360477487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09454881248537583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10414368055130593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5209089736256566, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -1.0731270055517712, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.346657658832185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38491182767779974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.6557170309803935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20337594787401683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.513680615537552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22544445505755256, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8625420060695048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2584335422227302, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.26033561249696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3673654628074966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6898444636185475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09454881248537583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33143406223601124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.510975494595687, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1683204758340856, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -1.2384647619639713, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.171479949610058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.699654326596152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42528270001750645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9797560973648856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5888003893208784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2300887485258518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4133086438928588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7508716464134985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.087697648220622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5159416138977864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2393707394973337, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4138177387883053, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44626122987102756, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6341472191288131, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.53355359293686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8958375413588874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6633988363359435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4400287263578908, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8894837121118635, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1909886241561196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48443734391012006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38491182767779974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.067525313435896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09465402008061963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.596162055545617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7568023218115989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.477393864337949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7562527108021357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5159416138977864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5672938531523615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.32684899664229183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.15448984017588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3897990343397326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7676117917643004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33143406223601124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2073005897385544, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -2.498595718259277, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3151043165108631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7689785407994862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42528270001750645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.067525313435896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09051886748397253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3271132817906253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43970527878804455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1426287343031873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.087697648220622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0239809609386321, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.138048808040157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.940500707865156, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10630530640405156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04762900471713494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06566351404251752, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3156207591299999, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.0013394767917303, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8894837121118635, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4162080000777917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4656802147019829, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.005004166869534921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.067525313435896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19202560871599825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1261629660325654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7990944611376634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.087697648220622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.683347335101553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2914664899995656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0595863763434603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45653268777940026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33143406223601124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03886418528709967, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.7691650997474517, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8920047429518105, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6982236822073828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38491182767779974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.067525313435896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.905932315429363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.40473294107080193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.477393864337949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8953899955616988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7956546874338086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2914664899995656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11372316847725938, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.15448984017588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.901222464624548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7259785655619287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33143406223601124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2994678166520293, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8920047429518105, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7689785407994862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6854066857385419, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.067525313435896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45026936876909684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22677589214393357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22544445505755256, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9113402398064987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.477393864337949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0395942536079905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2914664899995656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.15448984017588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45653268777940026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6027238268298931, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33143406223601124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.44930210451769637, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.0307212197908715, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -1.0731270055517712, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0283972748995605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30740528733626016, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.067525313435896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45026936876909684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5402343646187471, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22068227403104013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8082286285758387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0395942536079905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5159416138977864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7210308363321443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.32684899664229183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.15448984017588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0881688950643649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.99742327795291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42786674061142116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33143406223601124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2994678166520293, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8894837121118635, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48443734391012006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3958654276404936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.4332146006118616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45026936876909684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33089504591937463, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04312240476010537, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.477393864337949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8953899955616988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2914664899995656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.32684899664229183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.15448984017588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3239131574307501, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09454881248537583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1423272104715942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9272340906171677, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -1.0731270055517712, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0407466385459228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7689785407994862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5287538642350539, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.199079512459904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0298524260218485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19202560871599825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.873231015245266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7121110728143063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.398864181510585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5159416138977864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.138048808040157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.15448984017588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.039409834338942185, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2683399846550034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2486670754686595, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5550370543883203, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.045781114872158246, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.12111365322269141, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9986084400751363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38491182767779974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9901768983245005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23464876566261883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.477393864337949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0494056358526904, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2914664899995656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.32684899664229183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0595863763434603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09454881248537583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9320178470848811, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33143406223601124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07611542093641041, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -1.0731270055517712, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4266965606684274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.699654326596152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42528270001750645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8048019965595805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38371251137348517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.596162055545617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40104302168812334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.873231015245266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.148090985959362, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8219381273013393, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7210308363321443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.225364281364576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0881688950643649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7835016213581611, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09285291496632914, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.545810533642651, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8894837121118635, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38491182767779974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0893870468048203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23464876566261883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.252271939528931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8953899955616988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7254931502153674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2914664899995656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0595863763434603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8227413641284831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02557284185465747, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7307056255935185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6300085447767405, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03886418528709967, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8920047429518105, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3609308692638348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3972972572291191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4225897337234874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.013585493490338107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2335498867394032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46339194283572477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8201057450657525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08362588547009325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7780741744640655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7530883368913512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.954306753365032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.087697648220622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.882034476284741, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2915722406632018, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6385867438129508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11401040163737952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.995410648523344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5805214252934117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4684439033257728, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0826395267953104, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.6666692394102318, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.20301040379642676, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.013585493490338107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3972972572291191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07910490241675847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7780741744640655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7656583832230102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4225897337234874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36831779464561587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6322795951885676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2915722406632018, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6385867438129508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4401087450110044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5304384597984263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9996233946625, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.6666692394102318, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.013585493490338107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2335498867394032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46339194283572477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08362588547009325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7780741744640655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6294580653222094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5689807422637974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2915722406632018, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6385867438129508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4401087450110044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6678141786851306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5805214252934117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.818204855439644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9996233946625, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.6666692394102318, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.20301040379642676, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.013585493490338107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2335498867394032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46339194283572477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08362588547009325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2458560046272362, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5338316566914356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5689807422637974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1283970367824838, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4401087450110044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.995410648523344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5805214252934117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4370403060490609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.6103204137376395, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3609308692638348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3972972572291191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7099370879563096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4225897337234874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09710628150449896, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4997220829536406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2335498867394032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0146751326771706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18569165714574942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4705571439775385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4225897337234874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1874785790048072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5689807422637974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2915722406632018, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3468339929190656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04871975959550823, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5805214252934117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.818204855439644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.6666692394102318, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.20301040379642676, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.013585493490338107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6130579025680498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46339194283572477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6516025924521047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08362588547009325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7780741744640655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.789571511899955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5689807422637974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2915722406632018, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6385867438129508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.001484605936512562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34933770195502656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5805214252934117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.818204855439644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9996233946625, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.6666692394102318, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.20301040379642676, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7761037293706081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.752882052780493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04204456179904992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0694115172078075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8991217797439335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3113628613594057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.62093193503785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20903575498807295, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3972972572291191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12143208239945796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.482622583704959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4225897337234874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20209058828400717, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17285856935961516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.013585493490338107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8117161101398882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46339194283572477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19990532483689102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5509608163998685, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5689807422637974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6385867438129508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9394702814094256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.43491007439905893, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.6666692394102318, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.20301040379642676, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5267715060153749, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38573758450460893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1876094501147292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07894501767213236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.087697648220622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2915722406632018, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6385867438129508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4401087450110044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.548300357991623, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9996233946625, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.5813456201662073, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8581845084895597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2335498867394032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46339194283572477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06577366590490687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7780741744640655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.007676238818350445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5602244944528658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5689807422637974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5635630727201075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6385867438129508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4401087450110044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9895942063328098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8593924312416621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.601541419037888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2835266573580877, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.6666692394102318, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.13854086554460338, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26228535051371005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2103103564534043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46339194283572477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12934517916647154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.859132550492862, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.986630593702638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4225897337234874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.910729906551362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5689807422637974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1218088783920575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6385867438129508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5805214252934117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.818204855439644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5421575043870601, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.014488529535108513, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.20301040379642676, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3609308692638348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3972972572291191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15571033868303574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4225897337234874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5987486779735627, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3609308692638348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.352192993750487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.8541381758241595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.060050572059388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5549445429982065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4225897337234874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9412663976358517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5677381833190442, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20099552490169184, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3609308692638348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4744227154589438, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24927709902023792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21513816133969213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4225897337234874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.139881191924015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9185654876692299, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1467958240809786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34809488215260187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3889877798000092, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.195841786713689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4225897337234874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1209834962805276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.047640949983076664, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3737456537233823, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5939198114482632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3052510859360962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.4407559344937404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2624430267717075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1387533108291419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.890604316678071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6551364803768043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0725044645553155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.355769303409353, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7483030013850979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6212375125914524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8805654826952596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37856693654657075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.013585493490338107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3972972572291191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05322172701059924, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43664177847817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2411605423538545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.087697648220622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3955802903586005, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6385867438129508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4401087450110044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.818204855439644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9996233946625, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.4900487092503968, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3609308692638348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6341561410002796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.663919036564478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7715276085854594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4721200675768147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1331977197847838, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6034271401235105, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.013585493490338107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2335498867394032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46339194283572477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08362588547009325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7780741744640655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9864680033484926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.087697648220622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5689807422637974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2915722406632018, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6385867438129508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4898153227017168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.995410648523344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5805214252934117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.818204855439644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9996233946625, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.6666692394102318, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.9146806588788893, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1587316392876372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1616060062463738, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08362588547009325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7780741744640655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.087697648220622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6218110310315457, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4401087450110044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5805214252934117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.818204855439644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9996233946625, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.6666692394102318, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
species:
  - id: 134
    best_fitness: 10
    last_improved: 98
    created: 76
    members: [9900, 9901, 9902, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919]
    representative:
      id: 9811
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6039723759213482, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.2223784396102975, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.0763652469637575, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.3431688384979361, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.272375503501311, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.553293994899167, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4731142305949947, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2033007808657048, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2522026913272324, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7805721841609302, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.787897614713951, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.2405837355511915, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.587118094615133, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.6962608025600394, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.5105637317900995, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.4679632662706616, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
        - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
        - {innovation: 23, source: 10, target: 7, weight: -0.16302645350487854, enabled: true}
  - id: 145
    best_fitness: 10
    last_improved: 85
    created: 81
    members: [9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938]
    representative:
      id: 9846
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1831670803099958, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.03495746153413071, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.16013036353399, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.3837909518252092, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9853579588760242, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.46450760337846697, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.4429227824819955, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.5534389131751127, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.8593407772102781, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2863710670705362, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.5962634351330545, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.1598403688117918, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.224098881024428, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9446153379214425, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.647633917167362, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.056081706093167816, enabled: true}
        - {innovation: 22, source: 3, target: 10, weight: 2.845322813019789, enabled: true}
        - {innovation: 23, source: 10, target: 7, weight: 1.8221888496209675, enabled: true}
  - id: 158
    best_fitness: 10
    last_improved: 93
    created: 88
    members: [9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957]
    representative:
      id: 9854
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
        - {id: 10, kind: hidden, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.00481792469453, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6354966258461872, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.004590586856244, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.23524631893946435, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.7597139787645135, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8407850239520946, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.646498323514839, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
        - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
        - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 173
    best_fitness: 10
    last_improved: 95
    created: 94
    members: [9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9991, 9995]
    representative:
      id: 9868
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4266965606684274, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.42528270001750645, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.067525313435896, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5868851054474935, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.23464876566261883, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8953899955616988, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.4523239318670516, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.7210308363321443, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6227299742446066, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.0595863763434603, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.016135134266980496, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9841311017718196, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.20558902577432056, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.03886418528709967, enabled: true}
        - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
        - {innovation: 23, source: 10, target: 7, weight: -0.8920047429518105, enabled: true}
  - id: 175
    best_fitness: 10
    last_improved: 96
    created: 95
    members: [9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9992, 9993, 9994, 9996, 9997, 9998, 9999]
    representative:
      id: 9882
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.013585493490338107, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.23992036423621277, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4961816116751969, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.08764871906365679, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4540536996858464, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.087697648220622, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.686177655844116, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.4669153087596676, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.2915722406632018, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4401087450110044, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.23952155383807372, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0860386136073288, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.818204855439644, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.5529044492908026, enabled: true}
        - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
        - {innovation: 23, source: 10, target: 7, weight: 0.12424418119288128, enabled: true}
  - id: 184
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9903, 9904]
    representative:
      id: 9903
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
        - {id: 10, kind: hidden, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6039723759213482, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.402096887992013, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.755180112221816, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5531992539468795, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.3015859914541534, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.2610139539274274, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4980255565945656, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.340219966182646, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.2018136984908665, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.4024909606928736, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.197787952781392, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3186425263552364, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.5488482855884693, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.778242755171448, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.749917413682912, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.198566375499188, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
        - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
        - {innovation: 23, source: 10, target: 7, weight: 0.4532674356992662, enabled: true}
champion:
  fitness: 10
  generation: 13
  genome:
    id: 1345
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8917728190730088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8115399265656003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.00501858299750732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9721853813763446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2663260639545174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6109319872007004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5706537786312966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26742583364687583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.017728724769294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9876731523032027, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4089351918216435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8109054889877669, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8976519403623355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5663284383164047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4636699407076581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0014300506249959669, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5685580142960989, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03458994949087557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.29742070335819315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09769223289581519, enabled: true}
history:
  - [0, 5.844913290874931, 0.32653896718216385, 1.1499853305840086, 0, 61, 3, 6, 20, 0]
  - [1, 7.229942193916621, 1.230632645237685, 1.8875340303879364, 0, 131, 6, 6, 20, 0]
  - [2, 8.620061769186325, 0.9790775369685517, 1.8336635764587452, 0, 252, 3, 6, 20, 0]
  - [3, 8.620061769186325, 0.9510908232394023, 1.7089219856860498, 0, 300, 4, 6, 20, 0]
  - [4, 8.620061769186325, 1.3379797160646507, 2.003558398056545, 0, 474, 3, 6, 20, 0]
  - [5, 8.620061769186325, 1.0268624216358186, 1.910376649421371, 0, 520, 2, 6, 20, 0]
  - [6, 9.08958697224341, 1.1988826405823467, 2.0484221361772477, 0, 621, 3, 6, 20, 0]
  - [7, 9.966321252054813, 1.0597729739166295, 1.7890354244923306, 0, 717, 3, 6, 20, 0]
  - [8, 9.966321252054813, 1.1118998610529995, 2.197625920826797, 0, 800, 6, 6, 20, 0]
  - [9, 9.966321252054813, 1.1114697604422272, 1.9532102657503978, 0, 925, 6, 6, 20, 0]
  - [10, 9.966321252054813, 1.1895824163646656, 1.9658975761204207, 0, 1018, 5, 6, 20, 0]
  - [11, 9.966321252054813, 1.5501980896043137, 2.1780499451415656, 0, 1114, 7, 6, 20, 0]
  - [12, 9.966321252054813, 1.1679448353112196, 2.2863296434607414, 0, 1205, 9, 6, 20, 0]
  - [13, 10, 1.37249756423753, 2.4192850398849552, 0, 1345, 10, 6, 20, 0]
  - [14, 10, 1.752934196721234, 2.7569751656256476, 0, 1467, 8, 6, 20, 0]
  - [15, 10, 1.7467589526966376, 2.5393451703258556, 0, 1504, 7, 6, 20, 0]
  - [16, 10, 1.8339792134313069, 2.6904741462099433, 0, 1665, 8, 6, 20, 0]
  - [17, 10, 1.1317916292510428, 2.1428795252165083, 0, 1718, 9, 6, 20, 0]
  - [18, 10, 1.6583596001716752, 2.5090363446207777, 0, 1883, 6, 6, 20, 0]
  - [19, 10, 1.9521838954413828, 3.0680228887785703, 0, 1940, 9, 6, 20, 0]
  - [20, 10, 1.5550614099396736, 2.7614973261210998, 0, 2006, 9, 6, 20, 0]
  - [21, 10, 1.6425133612881735, 2.8384427749029615, 0, 2124, 7, 6, 20, 0]
  - [22, 10, 1.3393074194303525, 2.6695828795573284, 0, 2226, 6, 6, 20.01, 0.01]
  - [23, 10, 1.7581705242943653, 2.9291177107614255, 0, 2307, 5, 6, 20, 0]
  - [24, 10, 1.3783705808360602, 2.763045348652552, 0, 2422, 6, 6, 20, 0]
  - [25, 10, 1.289487010834417, 2.779092686142466, 0, 2506, 6, 6, 20, 0]
  - [26, 10, 1.530235257553643, 2.904904478799777, 0, 2618, 7, 6, 20.01, 0.01]
  - [27, 10, 1.1960009208030202, 2.508783250771124, 0, 2712, 5, 6, 20.04, 0.06]
  - [28, 10, 1.4705637456101561, 2.956996409379276, 0, 2822, 11, 6, 20.03, 0.05]
  - [29, 10, 1.3085141236696842, 2.6061595737591756, 0, 2915, 8, 6, 20.31, 0.31]
  - [30, 10, 1.3727895506485899, 2.3244854010359464, 0, 3018, 5, 6, 20.06, 0.06]
  - [31, 10, 1.267143682293733, 2.4472071449748514, 0, 3140, 5, 6, 20.31, 0.25]
  - [32, 10, 1.7278205597321536, 2.555767707022659, 0, 3230, 7, 6, 20.28, 0.2]
  - [33, 10, 1.6540463607946656, 2.6617780145482155, 0, 3325, 6, 6, 20.28, 0.15]
  - [34, 10, 1.4392217175156827, 2.4447709635690105, 0, 3420, 6, 6, 20.44, 0.22]
  - [35, 10, 1.4260330853564602, 2.8230126183166275, 0, 3500, 6, 6, 20.22, 0.11]
  - [36, 10, 1.296820070681401, 2.425415764288884, 0, 3600, 4, 6, 20.7, 0.35]
  - [37, 10, 1.2449887336900425, 2.150145570734117, 0, 3700, 5, 6, 20.68, 0.34]
  - [38, 10, 1.5439671507449366, 2.263181067284852, 0, 3800, 7, 6, 20.49, 0.25]
  - [39, 10, 1.8196741186139544, 2.5795011759783852, 0, 3900, 7, 6, 20.42, 0.21]
  - [40, 10, 1.6604726995312904, 2.405922196487496, 0, 4000, 9, 6, 20.5, 0.25]
  - [41, 10, 2.1477191320812876, 2.840940608914068, 0, 4100, 9, 6, 20.96, 0.48]
  - [42, 10, 1.929788975430643, 2.895203465678021, 0, 4200, 11, 6, 20.74, 0.37]
  - [43, 10, 2.126457573727228, 2.878263291755312, 0, 4300, 11, 6, 20.84, 0.42]
  - [44, 10, 2.062923968760494, 2.6093145970435754, 0, 4400, 10, 6, 20.64, 0.32]
  - [45, 10, 2.051292352677578, 2.8508010986592778, 0, 4500, 8, 6, 20.72, 0.36]
  - [46, 10, 1.9334602386621227, 3.018788095583021, 0, 4600, 11, 6, 20.68, 0.34]
  - [47, 10, 1.3931263703258348, 2.531190311795288, 0, 4721, 8, 6, 20.38, 0.19]
  - [48, 10, 1.8159584956059647, 2.88618674376928, 0, 4800, 8, 6, 20.56, 0.28]
  - [49, 10, 2.1556300208867145, 3.0656716114899205, 0, 4900, 9, 6, 20.74, 0.37]
  - [50, 10, 1.7069478120698631, 2.9551696937364054, 0, 5000, 6, 6, 21.38, 0.69]
  - [51, 10, 2.2690987550257278, 2.960198197613983, 0, 5100, 5, 6, 20.62, 0.31]
  - [52, 10, 1.74825389654149, 2.9950436147371176, 0, 5200, 6, 6, 21.22, 0.61]
  - [53, 10, 2.105381629696245, 3.2587886379168745, 0, 5300, 7, 6, 21.02, 0.51]
  - [54, 10, 1.811640687332436, 2.7444941641277456, 0, 5400, 8, 6, 20.76, 0.38]
  - [55, 10, 1.655858331567809, 2.9678995831039323, 0, 5500, 8, 6, 20.64, 0.32]
  - [56, 10, 1.6074576000049965, 2.4876284437316127, 0, 5600, 10, 6, 21.24, 0.62]
  - [57, 10, 1.8735498940268038, 2.606483142513036, 0, 5700, 10, 6, 21.18, 0.59]
  - [58, 10, 2.087198916158656, 2.8005111471873123, 0, 5812, 10, 6, 21.2, 0.6]
  - [59, 10, 2.024563188460639, 2.8090418463731446, 0, 5906, 10, 6, 21.36, 0.68]
  - [60, 10, 1.75090808319317, 2.7865598389606525, 0, 6000, 10, 6, 21.74, 0.87]
  - [61, 10, 1.5687316981168422, 2.8460413142287027, 0, 6100, 12, 6, 21.56, 0.78]
  - [62, 10, 2.000719494711798, 3.070820434506238, 0, 6200, 10, 6, 21.7, 0.85]
  - [63, 10, 3.074031453728901, 3.5922146449937316, 0, 6300, 12, 6, 21.5, 0.75]
  - [64, 10, 2.4795020614076844, 3.1032321665046507, 0, 6400, 15, 6, 21.59, 0.79]
  - [65, 10, 2.617865134356252, 3.150525151444701, 0, 6500, 14, 6, 21.5, 0.75]
  - [66, 10, 2.1646659346860764, 3.093077797525782, 0, 6600, 10, 6, 21.84, 0.92]
  - [67, 10, 3.126743036751664, 3.804837106579782, 0, 6700, 12, 6, 21.71, 0.85]
  - [68, 10, 2.203115857342853, 3.387948354389389, 0, 6800, 13, 6, 21.68, 0.84]
  - [69, 10, 2.6012177603341167, 3.492251101552103, 0, 6900, 13, 6, 21.82, 0.91]
  - [70, 10, 2.666260822202308, 3.5452925743255808, 0, 7000, 11, 6, 21.8, 0.9]
  - [71, 10, 2.929152875704629, 3.5901893015110002, 0, 7100, 12, 6, 21.88, 0.94]
  - [72, 10, 2.6102401378994102, 3.570331786458216, 0, 7200, 11, 6, 21.64, 0.82]
  - [73, 10, 1.9856434818825814, 3.291046594023198, 0, 7312, 11, 6, 21.8, 0.9]
  - [74, 10, 2.454162309960942, 3.3421364495443115, 0, 7400, 11, 6, 21.74, 0.87]
  - [75, 10, 2.8856008169357437, 3.526278124256399, 0, 7500, 16, 6, 21.8, 0.9]
  - [76, 10, 2.6204805083137384, 3.583482121298055, 0, 7600, 13, 6, 21.7, 0.85]
  - [77, 10, 2.244709229876222, 3.328119662119002, 0, 7700, 11, 6, 21.71, 0.85]
  - [78, 10, 2.5803387787953365, 3.5550137207380965, 0, 7800, 11, 6, 21.87, 0.94]
  - [79, 10, 2.772371805620962, 3.9176486279426195, 0, 7900, 15, 6, 21.54, 0.77]
  - [80, 10, 1.86990746014405, 3.32173485953528, 0, 8000, 14, 6, 21.86, 0.93]
  - [81, 10, 2.1365125181331384, 3.2784237343044027, 0, 8100, 10, 6, 21.86, 0.93]
  - [82, 10, 2.7292490602159085, 3.6744346982712295, 0, 8200, 12, 6, 21.74, 0.87]
  - [83, 10, 2.7232344747844675, 3.584519129155691, 0, 8300, 11, 6, 21.69, 0.84]
  - [84, 10, 2.2376374066011078, 3.342294069683101, 0, 8400, 13, 6, 21.7, 0.85]
  - [85, 10, 2.799022933414241, 3.6768290446834593, 0, 8500, 9, 6, 21.64, 0.82]
  - [86, 10, 2.1568325721255137, 3.49694637093456, 0, 8600, 8, 6, 21.78, 0.89]
  - [87, 10, 2.3126951345937834, 3.4773523346737742, 0, 8700, 10, 6, 21.84, 0.92]
  - [88, 10, 2.0878486198407926, 3.1385119236963592, 0, 8800, 9, 6, 21.76, 0.88]
  - [89, 10, 2.5314687502924884, 3.471767877516086, 0, 8900, 8, 6, 21.82, 0.91]
  - [90, 10, 2.5313521010305804, 3.450391693683782, 0, 9000, 11, 6, 21.54, 0.77]
  - [91, 10, 2.0923257611060087, 3.0453705054042377, 0, 9100, 12, 6, 21.86, 0.93]
  - [92, 10, 2.2361580148966573, 3.2424453080524613, 0, 9200, 12, 6, 21.8, 0.9]
  - [93, 10, 2.3325607671197575, 3.181345727606106, 0, 9343, 11, 6, 21.6, 0.8]
  - [94, 10, 2.2579046093348776, 3.464879976780269, 0, 9406, 10, 6, 22, 1]
  - [95, 10, 2.33359212112043, 3.446786318268027, 0, 9508, 10, 6, 22, 1]
  - [96, 10, 2.3704007461349095, 3.2422979784222354, 0, 9613, 11, 6, 22, 1]
  - [97, 10, 2.1161356259105255, 3.043374017439671, 0, 9716, 8, 6, 22, 1]
  - [98, 10, 1.8035734608387441, 2.969032089943949, 0, 9816, 11, 6, 22, 1]
# checksum fnv1a64 1b3c7c1ed8b3fc6c
