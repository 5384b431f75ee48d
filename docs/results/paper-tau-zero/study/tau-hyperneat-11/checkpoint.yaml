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

rng: 499251914733739981 4585296592384480513 3743322456115904279 4066394705260339812 11081093947716409073 10473457128683712060 4245806144872884605 14704260178341734302 8119511820339206482 5950425912679819745 13916598469718672119 7106047908940485807 6984283158604538554 10465206699522470681 771799517310223099 12845371235378723617 2186216631606709027 17159420281172836430 7087687457710288153 17443441936657259283 5062407746674379870 17017394506450988448 2017910145850996637 4307891503792544665 3644281557905393596 2365494119561858815 7198785265001009214 12226885466321608330 18018377307915402056 2558475029288616438 16694853709746355637 1724172939993065374 2488361902175094583 2213721918581767654 14746159194665748127 346769779171116487 14334901810555140401 428236613086845890 6689600600914876904 12491556803859957561 5956849592030301753 9174969026528876438 12570132864839612440 6504902153955273226 16507377191177416869 13868965206600466857 2491490414101489287 15698133004557596971 7421612201616365453 4528226246224413388 14496932762035432286 11709551080697105174 13149253842526762691 9855938748681744682 10573624488697414184 17726627101068977209 16385470517327358256 17556253922494369085 1012107899370441929 14558920521061560599 841835049647361401 10998923473324439721 1672840424332034412 17621391687108329306 10496738093061913850 3809553457606262449 1336336464728395260 16944273068675232420 15234403440608125202 12672986276507935690 3728544237973086346 8331841146886055759 4986610399318307059 8606122178242199826 5790530039035676515 11560342841827653033 15722887517489967954 8492722590482242389 10680273236482555794 2475245923403488564 5984911550865061325 10014700288629943332 3234616002243910227 1043084298622546581 17997419593894025225 12350416046701535346 16549830960853106942 2752690707606005874 17083200309322515457 15806690128325051536 17342254920448578975 15257790480476516098 14855435855246182683 9818057224634200814 641721897852628187 10094387099014715073 16350513825691762569 16333802248039486736 14410282104620328013 11976770864870742053 12774799894052033617 10415823747031603867 2612423330336851014 12114674969642510497 1606151376909848017 12230315718926610038 12988119049659323840 6391117596182072969 6333400109547522029 446813994216503312 17957286598631376045 16953292395971329628 11908165119774442791 662033514538830667 4661144801014950744 5272066582400399515 9239111499520771263 16281066649346650720 11003056910343780278 776293025205692042 6367227008517383122 11826823918888537239 1047913868304033119 4783023672414816100 12419727362501734586 9946075732050228907 5753776967894973721 13414118368228005508 15106304241101863973 17819273563091369746 715324708031200623 4783021303117639259 3428300827698503160 13712876448953928251 1120669695963454942 1243797712892845286 2637909798589325541 16875136570691014702 8046634875412388666 7859138499348262782 14051050808844203641 10838359614756600525 6820380910787115143 10314632744911842204 9820018140871485366 3827152069645650021 960309294998295539 9766595011966909739 1059115475812027320 7728721074160350746 15755613476261742791 2465125367758274194 1837706765374867327 399725059288934984 9066638811430655904 13375010528147094595 11650300310952927710 1634363659055695716 11697573990865191383 7325737897588286422 10636713630714307102 4704769806094498222 2534282961642525975 1678434694751405746 6501906375216209025 3192952904364705780 2476069910189308561 5884247323910649095 6456149917854283702 17125828589139485986 15569799009735543974 16943473721920624371 15045761748443127025 11211084617668183108 10050122568992380231 6712986119691556141 7998853807698903892 4312661246733948854 4211686230342124079 7373065373201208670 2716789433651005128 9363380814190759484 664593193038733112 10776006332135953462 17889700790901959335 4519120181870384786 1138703590107659548 12749852713417421817 10983993401321307970 2414768198894489205 10771798604427298974 198154109684701021 11211053245378689724 10617438078969589500 15800298336178232649 7983635045416628074 11420824939927469090 15369846426926385345 2626992159455411626 9417804351995364240 8577421726244631612 13166266009964355134 14623976882798420936 16970453600776108606 2621776912666881608 13877380203700483800 13160528051547584020 4919557979131224618 5903725076532698273 15862739441781208610 7994782848773527959 18415696075993559338 14772969112196617308 17644112109103050728 5534387700507442810 7521769095661720591 17414695950024338321 14605536618031216570 11724435243522377939 18073470195071559971 7168837401205027851 15353589841671126063 12478700738030828093 10507716758592910390 13954577444625073797 10745818107312338637 14827118231387864379 2327577251878530612 3747452987259054059 9196446644289595936 11251299334741285989 4346966761504348573 662036644694691840 16597893108599515213 9258295587448355498 1360915804092394195 15279520840778592890 9848403784603413799 18106533097721464868 16954757678282830783 2983503614437599083 9172278898882184998 17828626136673974234 12011976559020031439 10478641100851289542 15453732956286542093 17652161036774010843 8108656906027124862 6062906452356554323 3597454666551014020 18129606291192153003 1071816604582613638 9239283336760178201 14756231893204081258 10221560859226442514 10205734046180146953 14386803936745422956 5763531055216801458 7975588602880019897 889099950466727977 14400341452885097926 4798737432391075383 4424822480219971453 9100438760732107839 9019178348492525553 10946761449456513849 17355738167805225136 10708365368057117868 18053957700442293270 2005617847045398229 9410029951252067232 18070452492234465806 41577525094118833 1444448011685665293 16469016412395258391 6892766802256192341 7897841890371837393 4187887420686062410 1123557497408703782 7148263037350284411 12543493741122171064 7923126780900763150 14477822230869021752 14061747684126026431 17335854004759249542 12859017777559879854 6690135986945394517 8928033222155393270 346329023516593090 1672873004121237639 9753957677379472666 10577763609437596330 11376261685551898171 7328688873877458521 9742686732685024483 11258659738003846303 2525003393845462249 15820108867250639487 2550579041935733042 551621511296766976 702439893589959185 2786910129952313118 12841541109609792051 18206659103640265166 11555893873214079395 921994160552802830 10329015883193497849 2858749175087981373 8274511577758482128 10019089101137364143 7801534099330359691 3084275920918710860 227
next_genome_id: 10100
next_species_id: 160
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 13, 28], [0, 14, 30], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 5, 21], [10, 6, 23], [11, 5, 25], [12, 7, 27], [13, 7, 29], [14, 8, 31]]
  splits: [[0, 7, 13], [0, 8, 14], [1, 5, 11], [2, 5, 9], [2, 6, 10], [3, 7, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0705416457455392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4348836784081143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7214346827789186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11924724701872802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7470832937232254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5129512960638438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4572496858757158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.871246935860072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3122338751973801, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5285387346505698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8111925307445438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3580126272297635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.609395418555307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29899853096495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15898989180025735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3764483272303274, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0705416457455392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29692190471187274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3609534965484609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3049852955917927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9184668863576237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.531166522200823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7937062639159687, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28772310167718074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5981206712611724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0012889889199443338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5635613019354473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0219945854211234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29899853096495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5904564289178926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.207837964532446, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7607297895140881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0353043996704034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.160848461016271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.654673580507432, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22859199730739027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8436478528715963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5266880453779315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5391714302462807, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.414786903430994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6618115675950909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.517544549417898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0900783210785496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7057627491126602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8208356019277582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.531166522200823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0601540422974924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.964813949243778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7387537404691702, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8419649818871515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18781466695587623, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1023312262616343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5725500892797166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7728473683774558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.45025965071941, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2475801021071831, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5737495093382909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5733361189627323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28772310167718074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0466093919380928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0012889889199443338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22859199730739027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0585053944657488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9646919840230881, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5904564289178926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0705416457455392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8100246823193498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7728473683774558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3049852955917927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9184668863576237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3803959324733156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5737495093382909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5733361189627323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1447180694868313, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0012889889199443338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5635613019354473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.162750851506976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24543340818466164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3275441674347666, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.224224798218918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05869445345290708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6372500310123257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0048624883414106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8208356019277582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.654673580507432, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22859199730739027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8436478528715963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24543340818466164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5529415753978424, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49421656669480846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4863158348403187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6417108438170591, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0128872478633895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.531166522200823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9580500105135359, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10832828126614366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18080820614820053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.243069100208291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2479096879601834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.29607569981975046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.616209886084929, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0705416457455392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7214346827789186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11924724701872802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7470832937232254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5129512960638438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6784978665327153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.966125067684049, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5285387346505698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8111925307445438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14903397662510115, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.609395418555307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5792857822247931, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24543340818466164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3764483272303274, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2392295440473455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0475111668963217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5725500892797166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023483018203057426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3710698521084494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06502556074224453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9184668863576237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2475801021071831, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5737495093382909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5733361189627323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1757312174561958, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5435432444780325, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5981206712611724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0012889889199443338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5635613019354473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2705416787961315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23840003201290466, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.207837964532446, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5061086890703708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44874826820654035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8208356019277582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2625162722068577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08009797960095277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13510027671426544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18080820614820053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0087537683556502, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18781466695587623, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8276212175347755, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1024144527563147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9281043817197112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3609534965484609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.531166522200823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.194193793587933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2917161710039128, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18080820614820053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7605946955159978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48674656221316615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37358317958063836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7553986290723762, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10461376145207801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4381296809331725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6372500310123257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1066803145391555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3364454936233268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8436478528715963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3341561137713836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.098298337645296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0287109659536258, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1331772008454855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0649199687750162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0006877837892523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5777993274072584, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18080820614820053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6012130919254277, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.887390025619557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18781466695587623, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9705507953937549, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5322918406151036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6372500310123257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8208356019277582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.531166522200823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8515173494900428, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.456903184307845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2888498490184294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5105198057149927, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20689111203914373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8436478528715963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24543340818466164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6372500310123257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4237363583388063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.531166522200823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.402951013269934, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.215708002979227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4173650018872683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2479096879601834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24543340818466164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.616209886084929, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.015554182311885878, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6768725084191636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5564462122266376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.010303983978825926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.256911355480084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0128872478633895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.531166522200823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49633718619939315, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2909941340079245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4173650018872683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9523969277347775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8436478528715963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3746166923998551, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0705416457455392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46516044797639533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4863158348403187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8115989699343142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3049852955917927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2475801021071831, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.531166522200823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5226936822089254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.975518737661035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1807691071716055, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10245582858535417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4173650018872683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2479096879601834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5904564289178926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6996074034396864, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5508143526338904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4381296809331725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4155601793921138, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5666971333705115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.654673580507432, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.196440723116249, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9697418550126276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22859199730739027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7964644953097477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7191867225323965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24543340818466164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8168490407212725, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0705416457455392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4381296809331725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6372500310123257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8458903690775781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5129512960638438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4572496858757158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.871246935860072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0540661018408048, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3122338751973801, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9264794404460192, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5285387346505698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8111925307445438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3580126272297635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5113786511074687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8436478528715963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29658079075919264, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3574974907941832, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32683260968828687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3979189520632863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4928025875621486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.924248226702661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.956817409051309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.057999378453912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.158564198652323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5183453212140984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009778150988576234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4270174952706422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1942583815982362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7842856572108334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4493816119548123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2666371447507492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0277435198971645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6209598859121486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.096915018517575, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32683260968828687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3979189520632863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4928025875621486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.924248226702661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.956817409051309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9774786675195197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1091502580274026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9013687953022738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4732741975380461, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.849797373224097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4270174952706422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4086931281116061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7842856572108334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.18659986485550029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16867755974304513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.854643947581399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7147288069761624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.096915018517575, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06628697948821038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33036040487967433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4262262461299018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0529105116814383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.924248226702661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6909901900153315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3394754060502727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.158564198652323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5183453212140984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5933400650199315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4270174952706422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0306521212749447, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.38468412214747555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7424192588688339, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8474374453358305, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9088857363897958, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4834331449266793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2152143354471288, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32683260968828687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5880211930273962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4928025875621486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.924248226702661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7239700917295533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6087236357540439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.504194199993274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5183453212140984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009778150988576234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24547112087211329, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9925570716068701, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8869258642931666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2422504229429499, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4493816119548123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0902915491500647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0277435198971645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6209598859121486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3170791598439329, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7519607902644618, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22802471870945157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7172353962660392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.042189419480212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.398047030327123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.057999378453912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.158564198652323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.016234687120803115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5327856352783632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4270174952706422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0781110160808134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2348785764112793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.186866320590659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7424192588688339, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.820501594640835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0277435198971645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4834331449266793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.246720254506978, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32683260968828687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3979189520632863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4928025875621486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0529105116814383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.924248226702661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.016017168009527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.057999378453912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.158564198652323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24729854575034005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7980901511135321, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4270174952706422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5318916707685346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7842856572108334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39267189206724723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.35558207601614056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0902915491500647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.395807523062252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9635944846686477, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.096915018517575, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.607697751334308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3979189520632863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4262262461299018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4903768461800264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.924248226702661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1788811009380653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6087236357540439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.158564198652323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5183453212140984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009778150988576234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4270174952706422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0306521212749447, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8809149975750806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7424192588688339, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2666371447507492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0277435198971645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.451673471842454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.096915018517575, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32683260968828687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3979189520632863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4928025875621486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.550824146774213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.924248226702661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5525241406187344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2250631023780991, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.387953584004463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5183453212140984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009778150988576234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4270174952706422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6380894065771432, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03680041881650675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8922247110263514, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2666371447507492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0277435198971645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6209598859121486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.542225793460386, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4132566584937497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18157105003138246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4928025875621486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0529105116814383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2313976518144756, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.956817409051309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.057999378453912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3730044039373275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5183453212140984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2848021817373505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4270174952706422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2271372779178975, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7842856572108334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29242494604103425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8574770113241006, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0277435198971645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6209598859121486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.052333963773308, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32683260968828687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4344843145577331, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4262262461299018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0529105116814383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.924248226702661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.016017168009527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6087236357540439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5900400007735491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11521373627579601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5327856352783632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4270174952706422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10516117861885821, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8809149975750806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.043332544407815865, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0902915491500647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0277435198971645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4834331449266793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.096915018517575, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5093441239844241, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18157105003138246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4262262461299018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3286663688352516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.647121857660745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.057999378453912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5124923738604608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7312733441278672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6941673945326224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27008080331193474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7935145128585956, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39390951647103756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7424192588688339, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0902915491500647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8453698065685489, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2738519195101854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1690805896170535, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4411933158481096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3979189520632863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4262262461299018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0529105116814383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.924248226702661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.956817409051309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6087236357540439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.158564198652323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5183453212140984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5491133015106193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4270174952706422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9224314842418291, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8809149975750806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3002068613435126, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4493816119548123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2666371447507492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.32923311775538, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6834837075661278, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.096915018517575, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32683260968828687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3979189520632863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6232186368257755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.924248226702661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6420595319401237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.057999378453912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.158564198652323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5183453212140984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5327856352783632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6159983173163144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4270174952706422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0306521212749447, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8809149975750806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2196888906541201, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7424192588688339, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8345757333700379, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0704570406266547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6837206859601443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.096915018517575, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5267149198338018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18157105003138246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4928025875621486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.810568165713726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.13702154825096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.057999378453912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.158564198652323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5183453212140984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009778150988576234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4270174952706422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7079338645135319, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8809149975750806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7424192588688339, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2666371447507492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0277435198971645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6209598859121486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.096915018517575, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32683260968828687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8411940792348345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4928025875621486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.924248226702661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.956817409051309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.194411744542496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.158564198652323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5183453212140984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009778150988576234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4270174952706422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1942583815982362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7842856572108334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.877905415571939, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5345280156468804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0277435198971645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6209598859121486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.282423367649733, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37086562393919975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3979189520632863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4262262461299018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.924248226702661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.016017168009527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6087236357540439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.158564198652323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5183453212140984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09613998392843859, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7865321372224785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2814810578457851, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1942583815982362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7842856572108334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4493816119548123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2666371447507492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0277435198971645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.744416316695057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.096915018517575, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279570970938011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18157105003138246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4262262461299018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0529105116814383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8116737205135642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.016017168009527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6087236357540439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.158564198652323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5183453212140984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9883358358248853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4270174952706422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0306521212749447, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8809149975750806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2448408154688222, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0586959101021491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0277435198971645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4834331449266793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9878811297548249, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2829681266195924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15832670852621267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.898729976822867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8217599186963978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.255229538736508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20361404956187346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5961189741224229, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14272327688831715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42938674537676025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.541806989711463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.074904194087475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5746147358622045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46755206937937976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7524456754630924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8512233036853245, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.28153598008865843, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9808438096384775, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0248059552866193, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3875481871516688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11533213905768569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33979354500225933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8885927274807983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.218691703695885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3190731992999777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0231948954899446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10674148192885077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42938674537676025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6514803978333966, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7946479094668224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.074904194087475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8033788645643971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46755206937937976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5801809034458155, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8619120493897197, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.28515129186316646, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.28153598008865843, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9808438096384775, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0248059552866193, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.517080565703735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6543229131726561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7104944104046185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35688745361921925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.218691703695885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3190731992999777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0231948954899446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49726007471825406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0866736667168442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3791360723074845, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7946479094668224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8851889858187425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5576240067461284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49665447933115203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5801809034458155, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.555939374066386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.005567557661008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.043474084541338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8781088170418849, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2829681266195924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3064282765152925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.898729976822867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.39907765883115387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.255229538736508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20361404956187346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5961189741224229, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14272327688831715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42938674537676025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.01288645521870202, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0901128806101963, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.074904194087475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5746147358622045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46755206937937976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7524456754630924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8512233036853245, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.28153598008865843, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9808438096384775, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0248059552866193, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3875481871516688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11533213905768569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.50016467242173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7292530388295522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.218691703695885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8040661146159481, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2608581566328425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49726007471825406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3060698438964564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02335800484437922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.225628056984352, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8851889858187425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5576240067461284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5011870669931229, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.32890376556636935, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03175332230595018, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06740914261556319, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.043474084541338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.40552763254613045, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1936341582710672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11533213905768569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2360631344007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8885927274807983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.218691703695885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20361404956187346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5961189741224229, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49726007471825406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7439733388038912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7311775285877269, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7946479094668224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.074904194087475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5746147358622045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46755206937937976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5801809034458155, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8745376747414206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.555939374066386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.28153598008865843, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9808438096384775, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0248059552866193, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6760245783704328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.341206522258314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26478863674966185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2365425748781684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6865371161970146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.587420912318041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2601884098042234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7081059190098922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9494892190100164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39244119859705356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.351228562946582, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3008084199011237, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7375921903854407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1671594071091913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5265826451010247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7383284982565843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6037945639376125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7479692408706784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6988753674194308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1242402369354681, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06206468561873846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.341206522258314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26478863674966185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2365425748781684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6865371161970146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.587420912318041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2601884098042234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7081059190098922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9494892190100164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39244119859705356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.351228562946582, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3008084199011237, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43743421228450485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5957406532784774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5265826451010247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7383284982565843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8367612469203439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7479692408706784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3394519451943071, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1242402369354681, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6760245783704328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.277356144561838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5284117956686714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03759777235612627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9642781383874888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47829283531646505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1274198201627552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9811893997225072, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9494892190100164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35083294048682506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8743951690376546, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2550458166434371, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5886727000901215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.819305092055653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37170279004662576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.364331885292394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4713478184346198, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7479692408706784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6988753674194308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5090965633995815, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6760245783704328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.341206522258314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.600992635515131, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2365425748781684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6865371161970146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.587420912318041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2601884098042234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5427707378569562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6960188549863604, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39244119859705356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.351228562946582, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8585944907270625, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7375921903854407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1671594071091913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5265826451010247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7383284982565843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8367612469203439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7479692408706784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3394519451943071, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.33017849679187306, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06206468561873846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.075614736776536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.771360615285204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2365425748781684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6865371161970146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5193446340005448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2601884098042234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0281382776211685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9494892190100164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3043100403986365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2412387017154907, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3008084199011237, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7375921903854407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5456016714466324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5265826451010247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.02458009839383324, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6037945639376125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7479692408706784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6988753674194308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9162556655436969, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06206468561873846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.341206522258314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5284117956686714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03759777235612627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6865371161970146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47829283531646505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1274198201627552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.54768422643015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9494892190100164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4233105518080433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5391129186050145, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3008084199011237, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5454565857864428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7024778638860386, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3833289186437361, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.364331885292394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3587870199358545, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7479692408706784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6988753674194308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14007566255804704, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5164735213617384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19018815435831815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.562466316140629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286770332962262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9964949478604321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9016592987304448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1203995743674473, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.549504840978478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7641971576574507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3174697170751646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45491240677233036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47369551143934163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6580509543068872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02879759390672304, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3457719079759546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7396065163451693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.825224342401415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6652231853862807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.297008641025726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.218744026301553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2246379688576927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9016592987304448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3667738673588805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1521084030874966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.718563654935377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8409481344300769, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43927406667000213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5716791214703238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3174697170751646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.900335425342629, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6128365043111579, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3990290845634882, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11827518757701813, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0504388938741056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19018815435831815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9728097905817137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286770332962262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9964949478604321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9016592987304448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1203995743674473, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.549504840978478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.03358766961018933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3174697170751646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.948932954554832, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19691641513576152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6580509543068872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02879759390672304, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5164735213617384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19018815435831815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.894757897352374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286770332962262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9964949478604321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9016592987304448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1203995743674473, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.549504840978478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6066597977620432, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8277411862063246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8343400813085795, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7600200319681116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2791345407754109, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6580509543068872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02879759390672304, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5164735213617384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0615081356280744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4266258591625324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.562466316140629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3513516200522484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4581072339966814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9964949478604321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8403405515760696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1203995743674473, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.549504840978478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7641971576574507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3686232826879554, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45491240677233036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47369551143934163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6580509543068872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02879759390672304, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13410449998283297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4484193301292567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6107776187568605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4401362945466698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5911812065902424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.218744026301553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8925831211758832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9016592987304448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2826287938315961, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8397269107683378, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7153858632752468, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8409481344300769, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5716791214703238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3174697170751646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.900335425342629, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1889126047159254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3990290845634882, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26800994747790297, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3457719079759546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.716378814829372, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.825224342401415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6203653673817227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1460635354608004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.218744026301553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2246379688576927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.26126407215118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3667738673588805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1521084030874966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1966025830033713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8253177888735062, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14870492784352043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2300002980588045, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3174697170751646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.900335425342629, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3136306982653718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.792676813399918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11827518757701813, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7396065163451693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5082421656529341, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3844844825641161, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.169219782796026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.218744026301553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2246379688576927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8524595021980144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3667738673588805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.718563654935377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5716791214703238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3174697170751646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.472563956275451, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3136306982653718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6580509543068872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11827518757701813, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4096192792376899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5164735213617384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19018815435831815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.562466316140629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286770332962262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8063262512342328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9964949478604321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1335975557986702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1203995743674473, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6488443894403984, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9493689997618575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0015738300340796887, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4347510578606761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7156848425972149, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.43008154516129, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26195500139727745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6580509543068872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10324170313743866, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3457719079759546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5164735213617384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19018815435831815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.562466316140629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286770332962262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2246379688576927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9016592987304448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.228495299536522, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1521084030874966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.549504840978478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6209199832895491, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3174697170751646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7140075578965503, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47369551143934163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6580509543068872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11827518757701813, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2629946992089836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19018815435831815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.562466316140629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286770332962262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.862800531712939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9964949478604321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7689179322326292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1203995743674473, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5470970750266295, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.549504840978478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6247988549091819, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.42345959071843264, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9704481933824693, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45491240677233036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4430392044845636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6580509543068872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02879759390672304, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3457719079759546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7396065163451693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.825224342401415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19018815435831815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.297008641025726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.218744026301553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2246379688576927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9016592987304448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3667738673588805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1521084030874966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.718563654935377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8409481344300769, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8411648056366652, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5716791214703238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3174697170751646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.900335425342629, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14016869735107948, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6875195035552236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2734506439072806, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3457719079759546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5164735213617384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5589500902908815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23527074817692797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.297008641025726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8093752416811898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.14247403736024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9016592987304448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1203995743674473, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1521084030874966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8557254890013282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8409481344300769, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21654729571797637, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8077039075824949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.900335425342629, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0326202971759986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3990290845634882, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11827518757701813, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3457719079759546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7396065163451693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6980559988142327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19018815435831815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.562466316140629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.218744026301553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9964949478604321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9671921599501752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1203995743674473, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1521084030874966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.549504840978478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5716791214703238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3174697170751646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8772351017011459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.867409716074544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6580509543068872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02879759390672304, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7396065163451693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.825224342401415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19018815435831815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.562466316140629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5465157541510217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4292125095207941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49430564755184836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9016592987304448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3667738673588805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.549504840978478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8920772323327022, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3538409606454027, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5716791214703238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3174697170751646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45491240677233036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3136306982653718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6580509543068872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5790364164309177, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7036761148396152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.151631391730229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28658384125003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9342056182057528, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1240177500119297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4994728012166334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42350996293418774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47975331633839335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29778158117144105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8804098719370118, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8894934859052158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7036761148396152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5987553329956234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.662731451618974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.622814413094467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28658384125003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2000322189157615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4448916685686322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9895278044097745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42350996293418774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29778158117144105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8804098719370118, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47678506688663713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2797705907661898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7816361375606748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1601008344205461, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7463634948016283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3803171569586756, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9304519928827679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1926516161994778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7634257576210686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5698954613404325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9703157703604249, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29778158117144105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2443540804040845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47678506688663713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4192348290585621, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5058648841011111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.101220920693954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5211426124995968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5864357649971144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3803171569586756, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4939822982447875, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1926516161994778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6228899670145129, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19500045396425025, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29778158117144105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8894934859052158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.42547437023531315, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2797705907661898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07658840073768625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2933216656086027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3618582239678868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4368782219602365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3364976030684037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1926516161994778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8663966503698066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6594250546142926, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5082664350777932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29778158117144105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47678506688663713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.151631391730229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28658384125003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5645846940548045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9069443539630263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7290047010310087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.04981788451959, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8663966503698066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29767228232683673, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.559766123900064, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2899854730740251, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1442406034979844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6443592441280935, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0139177106424966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8302040153621484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2547306765950594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.411010801617947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.439165984173578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04320183195364491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1040723047429099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7678347931230415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5409993134083342, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.436391317321433, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43569902342332506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11958762057765226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9222296318089329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6507094131130813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.010759163205134592, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2505480682603927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0471921563710835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9499158296666119, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2728198736612273, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0139177106424966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6338300640313796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2547306765950594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4844892548966031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.439165984173578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04320183195364491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1040723047429099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007088809047607392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7678347931230415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6466564004784707, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4694506341522127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21870651987314793, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11958762057765226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9222296318089329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6507094131130813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.020656179225398974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.678222702808946, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0471921563710835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9099677685681047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2728198736612273, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6529160142272986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8302040153621484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2547306765950594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4844892548966031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.439165984173578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04320183195364491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27217351725920835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27389427469904004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28688745949106065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3280169614449091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4694506341522127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43569902342332506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11958762057765226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13754992297755275, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6507094131130813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6011771383514244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2505480682603927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0471921563710835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3887515461807902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1904485424817997, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9480138535334881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8302040153621484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2547306765950594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4844892548966031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4866829553226855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04320183195364491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1040723047429099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27389427469904004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7678347931230415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5409993134083342, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4694506341522127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43569902342332506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11958762057765226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7799471046032228, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23417862440620185, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.572832399596723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7562053232300759, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0471921563710835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3887515461807902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2728198736612273, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6124141376948614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8504665355976545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5906188104311064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2887587621054055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1389629914941621, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6486925682590052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.279743489085119, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5453844680384758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9777961507827677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7559817824864994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9319561262311986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0841572473042085, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3635843379388666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5980214855527803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5906188104311064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4805082212365706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48246866247025066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.66756483016826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5453844680384758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6672137591067044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7559817824864994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.13345081417975, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.400041508639847, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10187371146969237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5212815860103897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7869909758539696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20309945755162284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8566841059871417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2284711327341643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6560810280149103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5453844680384758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9610562618096031, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6368425179435513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1503671467294161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9319561262311986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.400041508639847, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06224987694876738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.122653488568708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8015063425968383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2284711327341643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5453844680384758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.651762574750772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7559817824864994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.397006525673735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7344022626732967, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5361638429217175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5906188104311064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7413007441975052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.378397991474805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7484672697160364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03191886504189534, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6430403192945624, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7559817824864994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7487897361908729, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4271776855275866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.400041508639847, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5096202999404813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5906188104311064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4558010298106611, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04922397541906243, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7559817824864994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9319561262311986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0755850581150657, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18788977782347263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.040827506464724106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5906188104311064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1703868129036899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5453844680384758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7677961047944042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7559817824864994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9319561262311986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.400041508639847, enabled: true}
  - id: 10081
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6557959893975176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5906188104311064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2284711327341643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7892495097426699, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.502829821166461, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9190145792159249, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.32594837506984675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5957122357120102, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.086114719591634, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.653196171216287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02583064238251148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4117104835023984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.366915448433182, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5453844680384758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.8884502946661006, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7559817824864994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4506083024347378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.400041508639847, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.076085850191709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5906188104311064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2284711327341643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6029034117677319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03928423487826305, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.051291259576744186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1314921420227306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9319561262311986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.400041508639847, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.862044991003462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.530616609122143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0388517394545589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5906188104311064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2284711327341643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.676467826394603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1057398997157384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5157779201444016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4952966001343491, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7559817824864994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9319561262311986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3047343957733046, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5906188104311064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2300475470386736, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5381081766462574, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6729633177727368, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.343091340025935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.99195753483397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3302018125959638, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9319561262311986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6200148449648455, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.015416968202129816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.048506958575268655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5906188104311064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4942835435807245, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2284711327341643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5453844680384758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6661173011928918, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7559817824864994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05095474366905106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.206755187300658, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5620507699403837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2284711327341643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5915760194082982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6123547710755362, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0275814527863374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9319561262311986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.400041508639847, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7154552657107223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0275463863104568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5906188104311064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2284711327341643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2232589727549552, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5453844680384758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7559817824864994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5194062882713957, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.709775180489252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2436207213805632, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17021426585331662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9341372490732238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.874296511931298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5071167344602576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.739662100218939, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9319561262311986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1079913676439253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.400041508639847, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5205615360079348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2606728248129847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27467003688386027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.542288917618492, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5066038776013828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.255349763207278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11831098532422858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5494846053477846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5453844680384758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0526628412129608, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8093699047275329, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0189677266927621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.400041508639847, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.263633441846164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27885274921576314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16410188647432558, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.109614532686951, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5453844680384758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7760189378288029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1795340886531696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7559817824864994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9319561262311986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6094961692974559, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.22012195080894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5906188104311064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2284711327341643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8645263854567573, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5453844680384758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7559817824864994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9319561262311986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.400041508639847, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7534487061218136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7059704907447115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9438509182229868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0035158939265023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9534889899103118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.431811791888532, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5453844680384758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.990117212040995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7559817824864994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9319561262311986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4838526221208994, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04762575481222231, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6453051488426622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08478763099654768, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4586937075386439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7617319184558047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7333597306467385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1241508525316433, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5453844680384758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.38670417903107834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3818835458536811, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0838719232289111, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8507258807363758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2154710160007525, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9521801333723474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4482964609933473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.417433222493898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7637368414160288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5906188104311064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5399372709367016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15580675312179032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7559817824864994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9319561262311986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.442427132307809, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.400041508639847, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.42951130230451884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06924223413233088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2284711327341643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.123444967720685, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5453844680384758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9378859301765199, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.591572594893767, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6590558393487584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.568813487187908, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.400041508639847, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5115866246641092, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21626555017665577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5906188104311064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2800268444751217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18597427327240695, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8314293626345557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1390528452073797, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7559817824864994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9319561262311986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.400041508639847, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9273653938292086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10026651875013975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.751026208459249, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5906188104311064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2284711327341643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5453844680384758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7559817824864994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9319561262311986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.400041508639847, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3457719079759546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5164735213617384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6440044221836142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8446443180512926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286770332962262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.079654156593877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7389954289518683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9016592987304448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.860175725277098, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5610875006976994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.549504840978478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1767063410845147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5716791214703238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3174697170751646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45491240677233036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47369551143934163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29207334151747266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9671442256068333, enabled: true}
species:
  - id: 118
    best_fitness: 10
    last_improved: 78
    created: 74
    members: [10000, 10001, 10002, 10003, 10005, 10006, 10007, 10008, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019]
    representative:
      id: 9987
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6372500310123257, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -4.1895658788621, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.02237153413286451, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.1263959838605446, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.312729539658091, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.2661295738506222, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5885764816760555, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6924506048456223, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.24543340818466164, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 122
    best_fitness: 10
    last_improved: 89
    created: 75
    members: [10020, 10021, 10022, 10023, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035]
    representative:
      id: 9918
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7272386674863744, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8999917995520426, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4928025875621486, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.029680282165807, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.272309305800876, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8203765328778592, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.1250789542642314, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.15111655625324094, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1558537427840674, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.808815950160183, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8606390158149317, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7842856572108334, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5791186866789331, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4493816119548123, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.757565183362626, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3903291250295031, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2366965760785813, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.1187548774230556, enabled: true}
  - id: 123
    best_fitness: 10
    last_improved: 88
    created: 76
    members: [10037, 10039, 10040, 10041, 10042, 10066, 10068, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098]
    representative:
      id: 9922
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8369847815753522, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.463546690974701, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.600124493723758, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4954376352499269, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.2574003627378834, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.13214774440213548, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0231948954899446, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6232804973556576, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.412157877105938, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.02335800484437922, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.3235318381433396, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1847878434541999, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.5576240067461284, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.49665447933115203, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6376733818200353, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.9316222216944055, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5089440087958728, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9660865667198766, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.043474084541338, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3701456467908569, enabled: true}
  - id: 135
    best_fitness: 10
    last_improved: 91
    created: 81
    members: [10043, 10044, 10045, 10046, 10047, 10048, 10072]
    representative:
      id: 9934
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6760245783704328, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.341206522258314, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.26478863674966185, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2365425748781684, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.6865371161970146, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.587420912318041, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2601884098042234, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7081059190098922, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9494892190100164, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.39244119859705356, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.351228562946582, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3008084199011237, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7375921903854407, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.1671594071091913, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5265826451010247, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7383284982565843, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6037945639376125, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.7479692408706784, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6988753674194308, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.1242402369354681, enabled: true}
  - id: 137
    best_fitness: 10
    last_improved: 89
    created: 88
    members: [10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10067, 10069, 10099]
    representative:
      id: 9947
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.5164735213617384, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.1591755999771984, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5437791422972882, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.1271772688379169, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5170184998857046, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4036636430482774, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.9016592987304448, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1203995743674473, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.549504840978478, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7641971576574507, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.3174697170751646, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.45491240677233036, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.47369551143934163, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6580509543068872, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.02879759390672304, enabled: true}
  - id: 153
    best_fitness: 1.7339921123244226
    last_improved: 99
    created: 99
    members: [10070, 10071, 10073]
    representative:
      id: 9904
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0139177106424966, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.8302040153621484, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2547306765950594, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4844892548966031, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.439165984173578, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.04320183195364491, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.1040723047429099, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.27389427469904004, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7678347931230415, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.5409993134083342, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.4694506341522127, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.43569902342332506, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.11958762057765226, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9222296318089329, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6507094131130813, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.572832399596723, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2505480682603927, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.0471921563710835, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3887515461807902, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2728198736612273, enabled: true}
  - id: 156
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10004, 10009]
    representative:
      id: 10004
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1023312262616343, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.5725500892797166, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7728473683774558, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.45025965071941, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2475801021071831, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5737495093382909, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5733361189627323, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.28772310167718074, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0466093919380928, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.0012889889199443338, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.22859199730739027, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.0585053944657488, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9646919840230881, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5904564289178926, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 157
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10024, 10036]
    representative:
      id: 10024
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7519607902644618, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.22802471870945157, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7172353962660392, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.042189419480212, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.398047030327123, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.057999378453912, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.158564198652323, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.016234687120803115, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5327856352783632, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4270174952706422, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0781110160808134, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.2348785764112793, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.186866320590659, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7424192588688339, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.820501594640835, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0277435198971645, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.4834331449266793, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.246720254506978, enabled: true}
  - id: 158
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10038]
    representative:
      id: 10038
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3875481871516688, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.11533213905768569, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.33979354500225933, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8885927274807983, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.218691703695885, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3190731992999777, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0231948954899446, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.10674148192885077, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.42938674537676025, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6514803978333966, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.7946479094668224, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.074904194087475, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8033788645643971, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.46755206937937976, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5801809034458155, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.8619120493897197, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.28515129186316646, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.28153598008865843, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9808438096384775, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0248059552866193, enabled: true}
  - id: 159
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10085]
    representative:
      id: 10085
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5906188104311064, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2300475470386736, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5381081766462574, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6729633177727368, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.343091340025935, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.99195753483397, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.3302018125959638, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9319561262311986, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.6200148449648455, enabled: true}
champion:
  fitness: 10
  generation: 6
  genome:
    id: 692
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0847442600965416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12306756685827097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3060042058531528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8573417953177059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18735833489725173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5647010955421391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.203999407411577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42130465077275764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9202488720967745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6709608667981449, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19706124735332486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5139312584272133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4206092153554535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14224712665482137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2018258843164469, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0591074119748667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2342853367191076, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6868015791900699, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562289646075895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7142705331204418, enabled: true}
history:
  - [0, 2.0540035624625466, 0.02061167880367403, 0.20436452594905577, 0, 0, 3, 6, 20, 0]
  - [1, 3.0368116911284555, 0.08467146270377116, 0.4210937466795291, 0, 159, 7, 6, 20, 0]
  - [2, 3.0368116911284555, 0.19267348210107615, 0.5360828689799263, 0, 200, 6, 6, 20, 0]
  - [3, 8.32894891315426, 0.51009481902355, 1.3905331875478524, 0, 348, 5, 6, 20, 0]
  - [4, 8.32894891315426, 0.55903651595547, 1.477448945013768, 0, 400, 5, 6, 20, 0]
  - [5, 8.32894891315426, 0.8657583591474466, 1.8659574371589527, 0, 500, 5, 6, 20, 0]
  - [6, 10, 1.099671977016232, 2.3414299470719238, 0, 692, 5, 6, 20, 0]
  - [7, 10, 0.8813129676842338, 2.1030947509711106, 0, 700, 5, 6, 20, 0]
  - [8, 10, 1.0991486638303334, 2.3715699141207374, 0, 882, 7, 6, 20, 0]
  - [9, 10, 1.1872725295187039, 2.538522503428623, 0, 941, 7, 6, 20.01, 0.01]
  - [10, 10, 1.2323878580691758, 2.438523637129293, 0, 1020, 7, 6, 19.97, 0.01]
  - [11, 10, 1.4309198797183615, 2.5975452331329945, 0, 1147, 5, 6, 19.94, 0]
  - [12, 10, 1.1610267377270227, 2.310001440347902, 0, 1200, 9, 6, 19.96, 0]
  - [13, 10, 1.5200982774444765, 2.59205373586327, 0, 1313, 10, 6, 19.99, 0]
  - [14, 10, 1.3853932473462347, 2.427529247793931, 0, 1404, 10, 6, 20, 0]
  - [15, 10, 1.0409750145132235, 2.2124239635736176, 0, 1500, 11, 6, 20, 0]
  - [16, 10, 1.7270272304676357, 2.6663625635757007, 0, 1600, 9, 6, 20, 0]
  - [17, 10, 2.0713700200181218, 2.8073661459213515, 0, 1700, 7, 6, 20, 0]
  - [18, 10, 1.515532405819198, 2.4176071680795626, 0, 1800, 7, 6, 20, 0]
  - [19, 10, 1.9295845871756225, 2.750010102894683, 0, 1900, 10, 6, 20, 0]
  - [20, 10, 1.842801115916209, 2.6807197229505615, 0, 2000, 9, 6, 20, 0]
  - [21, 10, 2.150473821558011, 2.902475624942342, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 1.6903734911451875, 2.856711102697346, 0, 2200, 12, 6, 20, 0]
  - [23, 10, 1.8477256509902242, 2.7674454028716666, 0, 2300, 12, 6, 20, 0]
  - [24, 10, 1.8232350339879508, 2.9398299420952734, 0, 2400, 12, 6, 20, 0]
  - [25, 10, 2.2867559225468073, 3.390348664935378, 0, 2500, 12, 6, 20, 0]
  - [26, 10, 2.4233668295482262, 3.0693145276580505, 0, 2600, 11, 6, 20, 0]
  - [27, 10, 1.9628435646726967, 3.0044726015299736, 0, 2700, 10, 6, 20, 0]
  - [28, 10, 1.9624905914818676, 3.0355783706213844, 0, 2800, 12, 6, 20, 0]
  - [29, 10, 1.8576902731674696, 2.8385276581617713, 0, 2900, 11, 6, 20, 0]
  - [30, 10, 1.6887562330379435, 2.9951076557901, 0, 3000, 10, 6, 20, 0]
  - [31, 10, 2.559716151825744, 3.416672456710435, 0, 3100, 12, 6, 20, 0]
  - [32, 10, 2.1837104981733306, 3.2869526592152, 0, 3200, 9, 6, 20, 0]
  - [33, 10, 1.964214017507763, 2.991868290158784, 0, 3300, 10, 6, 20, 0]
  - [34, 10, 2.48695898524707, 3.24151027746474, 0, 3400, 11, 6, 20, 0]
  - [35, 10, 2.328984810278088, 3.1195435707133443, 0, 3509, 10, 6, 20, 0]
  - [36, 10, 2.376762748365831, 3.0271482740490656, 0, 3600, 10, 6, 20, 0]
  - [37, 10, 2.466212543995411, 3.2261874994341957, 0, 3729, 10, 6, 20, 0]
  - [38, 10, 2.4685750049759543, 3.2672384920771385, 0, 3800, 8, 6, 20, 0]
  - [39, 10, 2.454709520485727, 3.2269049992512415, 0, 3900, 12, 6, 20, 0]
  - [40, 10, 2.427107335420745, 3.180712978085882, 0, 4000, 12, 6, 20, 0]
  - [41, 10, 1.8318102070011344, 2.7047813161982788, 0, 4100, 9, 6, 20, 0]
  - [42, 10, 2.0185333546200424, 2.980246323602136, 0, 4200, 10, 6, 20, 0]
  - [43, 10, 2.139760536890077, 3.1386314652303247, 0, 4300, 10, 6, 20, 0]
  - [44, 10, 1.883442547497183, 2.9674176169567996, 0, 4400, 11, 6, 20, 0]
  - [45, 10, 2.1442436608986344, 2.953661702388315, 0, 4500, 9, 6, 20, 0]
  - [46, 10, 1.7880889603400243, 2.905938513806139, 0, 4600, 10, 6, 20, 0]
  - [47, 10, 1.7021020576411479, 2.7571688634327174, 0, 4700, 10, 6, 20, 0]
  - [48, 10, 2.212393160139847, 3.2195326993243327, 0, 4800, 11, 6, 20, 0]
  - [49, 10, 2.0826177786045506, 3.2117782321430086, 0, 4900, 9, 6, 20, 0]
  - [50, 10, 1.9945334380980162, 3.0323026507994033, 0, 5000, 8, 6, 20, 0]
  - [51, 10, 2.084687944969738, 3.1732157469717115, 0, 5100, 9, 6, 20, 0]
  - [52, 10, 2.1568655155786765, 3.077309462457524, 0, 5200, 8, 6, 20, 0]
  - [53, 10, 2.249051933430665, 3.28662085654117, 0, 5300, 7, 6, 20, 0]
  - [54, 10, 1.973717803609498, 3.097064202438161, 0, 5400, 7, 6, 20, 0]
  - [55, 10, 2.0128946702669963, 3.1273604972920896, 0, 5500, 8, 6, 20, 0]
  - [56, 10, 2.625335527630993, 3.5170186431927184, 0, 5600, 10, 6, 20, 0]
  - [57, 10, 2.2214101727076185, 3.367495220798587, 0, 5700, 9, 6, 20, 0]
  - [58, 10, 1.8929358226267876, 2.9770923695872096, 0, 5800, 10, 6, 20, 0]
  - [59, 10, 1.658459507259949, 2.8878831410763497, 0, 5900, 14, 6, 20, 0]
  - [60, 10, 2.781946731822546, 3.4315816423359315, 0, 6000, 11, 6, 20, 0]
  - [61, 10, 1.9548815589799682, 3.1799849670070914, 0, 6100, 12, 6, 20, 0]
  - [62, 10, 1.998625907958814, 2.9043420489172282, 0, 6200, 11, 6, 20.01, 0.01]
  - [63, 10, 2.5475794314949307, 3.205185639252176, 0, 6300, 9, 6, 20, 0]
  - [64, 10, 2.0304667243025465, 3.049814923656425, 0, 6400, 9, 6, 20, 0]
  - [65, 10, 2.241412243944079, 3.246020955390271, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 2.0486040896287903, 3.1488495954502915, 0, 6600, 7, 6, 20, 0]
  - [67, 10, 2.0086310787501542, 2.8791634786808538, 0, 6700, 8, 6, 20, 0]
  - [68, 10, 2.2549583737404264, 3.2259442910219662, 0, 6800, 10, 6, 20, 0]
  - [69, 10, 2.2881965460969984, 3.0683355040647755, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 2.2754582409070805, 2.9559436991645747, 0, 7000, 5, 6, 20, 0]
  - [71, 10, 2.2353757817141364, 2.863208868704308, 0, 7100, 4, 6, 20, 0]
  - [72, 10, 1.4993085545147056, 2.629219120779862, 0, 7200, 4, 6, 20, 0]
  - [73, 10, 1.6447907572121085, 2.534777988943857, 0, 7300, 5, 6, 20, 0]
  - [74, 10, 1.4267463442458612, 2.239433082075384, 0, 7400, 8, 6, 20, 0]
  - [75, 10, 2.0009419466727696, 2.477449399876697, 0, 7500, 7, 6, 20, 0]
  - [76, 10, 1.6650773110313866, 2.4092037627280836, 0, 7600, 5, 6, 20, 0]
  - [77, 10, 1.6644129831911056, 2.5448630948024573, 0, 7700, 6, 6, 20, 0]
  - [78, 10, 1.4136812461839343, 2.218638821051182, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 2.00411868343243, 2.6247110502111446, 0, 7900, 9, 6, 20, 0]
  - [80, 10, 1.8073403590879784, 2.5815485845693047, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 1.7016743466751612, 2.647050234079516, 0, 8100, 11, 6, 20.01, 0.01]
  - [82, 10, 1.8767066430924628, 2.632491150183353, 0, 8200, 10, 6, 20, 0]
  - [83, 10, 1.959899030533411, 2.6888685663154983, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 1.952148590637085, 2.8569051990214476, 0, 8400, 7, 6, 20, 0]
  - [85, 10, 2.2049929358190217, 2.845609426054861, 0, 8500, 7, 6, 20, 0]
  - [86, 10, 2.262620161759452, 2.9805617026092763, 0, 8600, 7, 6, 20, 0]
  - [87, 10, 2.2922866521694205, 3.0366147536824184, 0, 8700, 7, 6, 20, 0]
  - [88, 10, 2.2863968291856063, 3.0838487795087626, 0, 8800, 8, 6, 20.01, 0.01]
  - [89, 10, 2.256193176034148, 2.8936405014929716, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 2.063962953564005, 2.9851994055747393, 0, 9000, 7, 6, 20, 0]
  - [91, 10, 2.299277925113513, 3.280374673174223, 0, 9100, 5, 6, 20, 0]
  - [92, 10, 2.724996902337997, 3.2683759273554536, 0, 9200, 6, 6, 20, 0]
  - [93, 10, 2.3331429299651782, 3.2170648248596896, 0, 9300, 5, 6, 20.01, 0.01]
  - [94, 10, 2.380936582799662, 3.0894172215087576, 0, 9400, 6, 6, 20, 0]
  - [95, 10, 2.138579440806938, 3.13829439070594, 0, 9500, 7, 6, 20, 0]
  - [96, 10, 1.9192376857523417, 2.757755363289722, 0, 9600, 6, 6, 20, 0]
  - [97, 10, 2.999066373207376, 3.5221834822021534, 0, 9700, 11, 6, 20, 0]
  - [98, 10, 2.4660618267917416, 3.2239256000679664, 0, 9800, 9, 6, 20, 0]
  - [99, 10, 2.4874617698574606, 3.355304716144261, 0, 9900, 9, 6, 20.01, 0.01]
# checksum fnv1a64 89f0a61f37933683
