taugait_checkpoint: 1
generation: 2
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

rng: 12152579745264531594 8452611080104663570 4933613371962804771 6205692101860960180 4780533880922645385 7315610666561577458 5174713810590845936 15957974123832752330 2256842619934190814 13231784205212779303 11429592890609687752 7546164142834288423 3509508952042749413 10219032077413942183 5840127894821000737 14702731964612767332 7637088777270931616 1840406035609928689 9359931517703451507 8125662689687425467 14861430998312305874 1503894064484990648 13798322514911224185 6391265797963309968 3205168938011775898 6890692015203933093 2739347182983779332 10241084764020728557 14911818630741229324 11647689371704139008 9304209500253906121 16950917820843400821 16535728585683508257 8207488074760737786 9657479606990289117 14087175259030711975 7837371913877911421 14967662823839346153 14292786024469399660 10913018499777485294 14797804089039148825 15581824512772897759 3683682580470741451 11037603804483235177 10024305491281263390 9234945588223210680 15350729698510013181 6832088999681392818 4841311176900606262 13386572503488008105 6603174102459343444 6168498539062253557 779262738499445122 11482868462407786873 15544015489455156838 1204153721778199477 1656792625011051079 7564018486917514136 4460062123884779310 8098751617109818375 9748364861880288613 1784980984088938048 8246677422543745923 17906417302641073500 6984111826369898382 9219538808891766451 15222511957833241215 1089364509996277831 9853143387749035476 9669065565806877523 4120979862087411299 5059464278543325064 15464411903134731777 17122048561194100638 12107743963233726173 16430112711666418686 8227009705661772783 13928695682971240064 4666873613316507676 9157380385375309746 12355359338310266182 15148267661134187189 2557858207638412688 4206995032061159677 849213094945814531 18133998442791667971 7664848535153233331 14787553801808492483 6036811271624120426 7877403601256843977 13222306725740277426 6406403602398813913 9228038145057324632 12587921270469657406 1875659192906681932 15861178762900300627 10430341444606458677 7623744849699698606 1494221632758314652 1234092160938549508 16454688650231225477 12934039597229037418 1166479244066781625 2164599285214628817 11053779499942235216 12121204652127854570 10666249196317070035 4465918555411274459 1661709847247837027 15808148503903783825 15155591870600526823 6110471157697254776 10960491817506376191 1155813835074551736 11925395637754862158 17498306066436131222 890133331744454947 3906884672431148181 15735828197571729776 3347496951643642920 292292487912048864 2073173562831304048 6019689360233640851 16043702450958846042 16923663284692433995 10115518679162155590 9312373789195558328 7261953228166649225 5707562473449158515 2064794662272489950 3510338593335544699 12473249605460490830 11028779536555717857 9276877979139500139 10265461173594655984 6870086150577616588 2579442045445104133 17129917581171092016 9464603517796207375 14631771012083166405 14373805254148037494 585917617416838654 17943589711631905976 3212718606050415381 8330252042835712567 3914984230084854267 3903463045745017295 15188531596373129335 2597443838257449434 16198111860596527517 10061322437784532772 678951873631187637 2162075254591491057 16190761738689891136 14447002909171719518 13593835777548828506 17524911010645513163 5295031319258481053 5783997439699925883 9772520878800296405 13739323313661555150 14294484336957134083 5918749188808568490 13823275984910652093 10430533891138307970 5235762190075217883 2845162897863286984 876518874273697534 4877573268094592644 4058902147107117502 15900745212328072943 2669776268560976384 71434461741160685 4370943200167164294 13858014473598431154 16009265816341669229 10304995889231866128 12517559856611506818 7145360910023002480 13947677302153999533 755132621350649923 4883123037246932867 2542747225825272339 3786004156978284237 3364606351291488524 3354873499629932296 6735862729247160736 14111973030369159786 8187561569201798303 14182023872515448072 2460593453844238695 3846260128545057680 5774073750868918392 8912635294337051412 11700854677843597233 4352045850337275094 17664585916331873113 15819926359896275747 5969907961884648735 14968886819393080346 13518727333371647774 15515891914130210144 2141713989694627093 8305994375262618615 11221889659766501965 1103500440962456346 11624944730965311676 5130681395569565713 2108355760420831984 13850477442199425268 16233253255286831755 302709306768623060 11913938767812450734 11766418522091678319 7175779258433046947 281209151896303977 16918409221397587886 633341931164823130 7404466906734247054 11946375162506315227 17732913994582502334 13055920966823211575 5003905329014830418 18144785541806082617 13703542960049836049 14162348042173857491 3670674831889172916 1439709665271896779 16341314277238924723 461635367461034512 17875627537958916003 7738492014970068968 18300886795623190067 17059025505390452219 4915702097006078541 2039668003329176338 11099397168414150889 4839220688438057855 6571520096173406301 4518580305055246733 16211376725247278412 5816809171804692227 3919213629670369626 10410214719425810937 2376389758283086896 6532400380691063033 9645120877333242963 16988607666850087046 4138416409328519428 13646913803623158532 13139041365616812141 15273261908664555649 10997645995620024254 14076254505054108083 13268961693435212017 12788960421111259491 464765290098439780 11053224026550450985 5779859233961982503 13217607740815732111 278822163820944183 17732045992568488335 17946849108078094571 5752159717475176777 2140681435786330563 11293741108415214833 17775763848658463289 3719025741876098002 5616427408754529935 14412826319926055375 17353013356490225471 3224851192718176576 13367111690008610964 7203177874166618916 690254111204771599 10067500075652140434 14261971523267249428 7784313526691784647 8780233178378685651 1154280258633716329 15470155618440318435 1874760003940869765 9802126910860633744 9934564972650565547 4151248064061939233 12233591822474409872 9281894807540509076 3567663628475646941 10093417684559450064 6450385439256712973 8514502917818645040 13048329714223870238 6580814779401181315 9597672449538907377 14649793788065391674 3198489214515996776 15133171519333510716 14578383621932467343 1137685357884437251 12909383871072030305 15644372375012714761 16650742673374053461 5622428251716950756 13332197430309408466 11085886267772624266 6591002599243309864 6338830283671338785 891666443474773182 11549483669672229652 11667544964950002717 7171469877762762801 14266842706935776031 281
next_genome_id: 300
next_species_id: 1
threshold: 6
innovations:
  next_node: 7
  next_innovation: 10
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9]]
  splits: []
genomes:
  - id: 200
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7479012403336578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08456040336317128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6338418243892112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.028565433967294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8316227492753752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3518301541956943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2814520629210252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
  - id: 201
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33697830008833574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7704874643060038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14270493961592928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03363955175466071, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6524453053247637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6930927797959832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1268569853151942, enabled: true}
  - id: 202
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.105803787405846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352746214022143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18850125934238204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4812573858650284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09596447924255869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8964668356190033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1749365017367162, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5018813523108303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6930927797959832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1268569853151942, enabled: true}
  - id: 203
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07730899593383009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2665217218911566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18850125934238204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7828228899376312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09596447924255869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1130625896498914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6824171577769236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7783524675920988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1103643188073096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5500497981607326, enabled: true}
  - id: 204
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9367543060639414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.991138634980288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455554055125191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.936374333398607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2868290356880987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865908491008182, enabled: true}
  - id: 205
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.099221922402735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3327480987234328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42140899519317426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47365626605921274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8318163859371532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8854868024569027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7403365393289263, enabled: true}
  - id: 206
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4010539772974473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9322441331365467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6393400504601224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5725640155534522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7460093440404494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26885509616185566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7403365393289263, enabled: true}
  - id: 207
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5277168161733563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5642049259852108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8627791978865957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8885458910426811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18228160201373356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6427553470221976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8854868024569027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
  - id: 208
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8991586978955513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5321396825658953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9935249789753178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4150806567232546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.90052444101771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39331247502892186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20624846721208717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8282388884646739, enabled: true}
  - id: 209
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7016326979907707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352746214022143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2722419858714114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8068836846560625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.513742289563539, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2363547607064418, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6930927797959832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48875322090290485, enabled: true}
  - id: 210
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2449071875704416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7105282651005724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.773743189995032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03158035491366229, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8257396482556412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.375744325448075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12762230951684073, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16447424654042964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5956006210231662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49123411396288863, enabled: true}
  - id: 211
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6566448788909747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9789199881884394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4863962206789803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31207578105587497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8257396482556412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7881793683774295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12762230951684073, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16447424654042964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2190292581428706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9344058326588628, enabled: true}
  - id: 212
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5321396825658953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3494733599330306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.129308690704103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20624846721208717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41816064226408933, enabled: true}
  - id: 213
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23712454671314664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08257525489898043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2850313707812969, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6090650452980755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7547724103739459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5603415410500877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.597796518724921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811297463551575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3114849508420654, enabled: true}
  - id: 214
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5606965534350841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0467935818132246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7704874643060038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.129308690704103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3032185490533643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21566669497396052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41816064226408933, enabled: true}
  - id: 215
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.783122421007963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6014433090278654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1234131339275932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8406866026170897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6427021146760024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6973100858369445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6844595682897847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16447424654042964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38234130978800396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38228324895678245, enabled: true}
  - id: 216
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15402056972280515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.036417241281137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9891770802306952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47365626605921274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6324447119126116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9319946933574554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19454754291042775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4769126294483958, enabled: true}
  - id: 217
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.021804422860472128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5737174777417275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6092600473984535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3174368213063485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1285604471093812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.038414159142030835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.513742289563539, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4146630572271818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21502527958245193, enabled: true}
  - id: 218
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3597982769616985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7105282651005724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9585668274836532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.331072853221426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6427021146760024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.375744325448075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6324304612558322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16447424654042964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7406686116021419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9344058326588628, enabled: true}
  - id: 219
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7876541133528694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7105282651005724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24665739754509913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.517337237836655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5641892848361265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7788431098894865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12762230951684073, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16447424654042964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17258221393953058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5917197214350258, enabled: true}
  - id: 220
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.783122421007963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8370167381025044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9208247494016703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7248609825710746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623871270399059, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6973100858369445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.420427771944327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24289556524901812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38234130978800396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2889629808271272, enabled: true}
  - id: 221
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6014433090278654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.773743189995032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.083357045088988, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6484079950315578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8863357953137427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4982595393532994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12189613162768076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38228324895678245, enabled: true}
  - id: 222
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8991586978955513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4242304751163083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3273158012659445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3494733599330306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7547724103739459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.90052444101771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811297463551575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41816064226408933, enabled: true}
  - id: 223
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0651828882258005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12091624948066815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5043136870246747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1737841315917212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623871270399059, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9324506992127013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7670952368447406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9314221078145906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24814401710508616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5805805607974632, enabled: true}
  - id: 224
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5606965534350841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5483041675572142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6733572191162492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7298545090537922, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623871270399059, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4241743363464295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0216357279011643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3032185490533643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10296067703143519, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49123411396288863, enabled: true}
  - id: 225
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07730899593383009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9367543060639414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06381243181845342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47365626605921274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455554055125191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48104623467134044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.179141896503206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32244114191165624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6539014067247777, enabled: true}
  - id: 226
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23712454671314664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10454391762769322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3388296414430535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9915516924728983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.129308690704103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3403585156547595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7642736035419091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3303701708452238, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3114849508420654, enabled: true}
  - id: 227
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6220297129935286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352746214022143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.028565433967294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8316227492753752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3518301541956943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2814520629210252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9001674814400353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1268569853151942, enabled: true}
  - id: 228
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6910254211077231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0011811061899047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08859500946310028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9033580088777169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9620691288562981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.042660677534117175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.420427771944327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9314221078145906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14766907615878827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49123411396288863, enabled: true}
  - id: 229
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.374368607626891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5642049259852108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.568252710750156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8627791978865957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.129308690704103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.201879429845402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.007265328183728714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3819141619898088, enabled: true}
  - id: 230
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5321396825658953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.415672252889828, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3494733599330306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9984744371477782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.962905225786141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20624846721208717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41816064226408933, enabled: true}
  - id: 231
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8445426652818062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8807675781892782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37614178322288383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20624846721208717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17180495544286667, enabled: true}
  - id: 232
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8991586978955513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2908498667631043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09973631839585456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5560953859050208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3360439065481353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811297463551575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11369995245652031, enabled: true}
  - id: 233
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0651828882258005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8370167381025044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5043136870246747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.331072853221426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6427021146760024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6973100858369445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0919506792841256, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9314221078145906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6899212843931732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5805805607974632, enabled: true}
  - id: 234
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07730899593383009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9367543060639414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.00040457043567188045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.222545576073795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6427021146760024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455554055125191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4129064947179642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7783524675920988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2868290356880987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6214948154539359, enabled: true}
  - id: 235
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8991586978955513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3275600423142856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3273158012659445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8049153851432479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6637970943448099, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8327526891065846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5071058758513713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4165521824887308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811297463551575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6024805719231345, enabled: true}
  - id: 236
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0651828882258005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06008315932028441, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6652451401548792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1737841315917212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7547724103739459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7670952368447406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1597992222060005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5147939862472395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11369995245652031, enabled: true}
  - id: 237
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2331073579831435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7250109715796839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49283075469681936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3494733599330306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6637970943448099, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1378862715972522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.90052444101771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4165521824887308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24605371879187976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6024805719231345, enabled: true}
  - id: 238
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.099221922402735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5321396825658953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0364842686062086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4339853049168285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6045348582483381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.692351324765781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39389625268799305, enabled: true}
  - id: 239
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.139271173700286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13130087669544144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3273158012659445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3067592705831887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1378862715972522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4165521824887308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811297463551575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6024805719231345, enabled: true}
  - id: 240
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07730899593383009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6201476223933154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9585668274836532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6964331721932542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2981917812009215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455554055125191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6168080710111195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7783524675920988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2868290356880987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865908491008182, enabled: true}
  - id: 241
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1778034281571927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10454391762769322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7704874643060038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8257396482556412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37831979193675846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48828343019043297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.597796518724921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8208987836709585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3114849508420654, enabled: true}
  - id: 242
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08179719557834808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12412528144755743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6092600473984535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47365626605921274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.038414159142030835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.513742289563539, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8150929438584124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10401695886112855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48875322090290485, enabled: true}
  - id: 243
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5710965798577461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4544611443622489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18850125934238204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8627791978865957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8885458910426811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6345036109735938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6427553470221976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5018813523108303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28490676633880463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
  - id: 244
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352746214022143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0642546701478115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11588612236621026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9398276409069599, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06747840817836848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5810055029704477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2363547607064418, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5924010257886014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1268569853151942, enabled: true}
  - id: 245
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16433865062708425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5043136870246747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3494733599330306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9620691288562981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.042660677534117175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0907637369208194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9314221078145906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10539679003296443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41816064226408933, enabled: true}
  - id: 246
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5710965798577461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5483041675572142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6733572191162492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5959569255524169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623871270399059, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9324506992127013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6824171577769236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5018813523108303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28490676633880463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49123411396288863, enabled: true}
  - id: 247
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8194372049239806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8807675781892782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6975418045534066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47365626605921274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6491603181408886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7460093440404494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19454754291042775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7403365393289263, enabled: true}
  - id: 248
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8444364342862221, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6014433090278654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4420032540748886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.01591419469742611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6625641017990311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8573741387033453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8863357953137427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17848930801019072, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19454754291042775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38228324895678245, enabled: true}
  - id: 249
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4010539772974473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2957275354433485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24113635380397885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7547724103739459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0301533655937583, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28657000538050004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6312585778033909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6214948154539359, enabled: true}
  - id: 250
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8991586978955513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12091624948066815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3273158012659445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1737841315917212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9620691288562981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.042660677534117175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.90052444101771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4165521824887308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.466826106167725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.971704906635241, enabled: true}
  - id: 251
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5710965798577461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12059510457484174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18850125934238204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8753802671339299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09596447924255869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8964668356190033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6824171577769236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0501770382927123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28490676633880463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.844272142894134, enabled: true}
  - id: 252
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7876541133528694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4544611443622489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5955554730588914, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.517337237836655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5641892848361265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7255149537190305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6824171577769236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5018813523108303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9017493416949575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5500497981607326, enabled: true}
  - id: 253
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7479012403336578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6014433090278654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6338418243892112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.328315340469758, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3266539063054772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8863357953137427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2814520629210252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38234130978800396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7948138998856439, enabled: true}
  - id: 254
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.099221922402735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5642049259852108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8627791978865957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0682788214722463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5152978346141412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6271577844566878, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7460093440404494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19454754291042775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
  - id: 255
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07730899593383009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2908498667631043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3273158012659445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1809018585377251, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6427021146760024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6674583463974626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29491794519878867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5090649092602204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811297463551575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3638449858049483, enabled: true}
  - id: 256
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.783122421007963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0799823351136482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6733572191162492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.331072853221426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623871270399059, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3354583250929628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6324304612558322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15782625557427105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8294185221071105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38228324895678245, enabled: true}
  - id: 257
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7876541133528694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34918086040433033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.005346134589796825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.517337237836655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6532313418340542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3266539063054772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6824171577769236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16447424654042964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5131336760318645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38228324895678245, enabled: true}
  - id: 258
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4448285715247418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.69365175833302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8156916247492033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49672633515650183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1295603417361435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7460093440404494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19454754291042775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7403365393289263, enabled: true}
  - id: 259
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17167020372635888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4544611443622489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6092600473984535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8753802671339299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9949421638620297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8964668356190033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3619083603721678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9257813356838821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28490676633880463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18650455080567074, enabled: true}
  - id: 260
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5606965534350841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4010539772974473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26986445979203677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08074747810669802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7460093440404494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19454754291042775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3847294316862657, enabled: true}
  - id: 261
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4587906011733256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24665739754509913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.517337237836655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5641892848361265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132951305232042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3640789124916741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6930927797959832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5917197214350258, enabled: true}
  - id: 262
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4010539772974473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3494733599330306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5621957265493613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1076237379640656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41816064226408933, enabled: true}
  - id: 263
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7946235286711878, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5483041675572142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9085607150439949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19763607457442353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0608528614660497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42054788567620105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2190292581428706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5597764696198133, enabled: true}
  - id: 264
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2449071875704416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5483041675572142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.272162841257939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.331072853221426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6427021146760024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.227110287590441, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6324304612558322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24289556524901812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24814401710508616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33478295129982627, enabled: true}
  - id: 265
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.099221922402735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5642049259852108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7248609825710746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8885458910426811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9324506992127013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6427553470221976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2010413108664237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8296504038300361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15148684338040458, enabled: true}
  - id: 266
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4802773510742939, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8807675781892782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7729637609863511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06779926263193997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5153568884695154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24123344849199313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25297165550539125, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42054788567620105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2190292581428706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7403365393289263, enabled: true}
  - id: 267
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5606965534350841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8807675781892782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21027697836813863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47365626605921274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1295603417361435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09775957818074955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0219977298084544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7798575394629201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39574816184056333, enabled: true}
  - id: 268
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352746214022143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7501155412344882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14270493961592928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0974333219457566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3518301541956943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2363547607064418, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6930927797959832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1268569853151942, enabled: true}
  - id: 269
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7016326979907707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05137779649700924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6092600473984535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2722419858714114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9949421638620297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.038414159142030835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.513742289563539, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9441411379310216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42885825003843614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48875322090290485, enabled: true}
  - id: 270
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5404858888380697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6014433090278654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.773743189995032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.609042355833282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6484079950315578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9324506992127013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8863357953137427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16447424654042964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5065755492745361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5779500813596377, enabled: true}
  - id: 271
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8807675781892782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1669909921533539, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09822840213969791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33545953726387623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26601579514423696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19454754291042775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41816064226408933, enabled: true}
  - id: 272
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44192206842316306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5483041675572142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5153568884695154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24123344849199313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4531691645183624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9045981255070716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2190292581428706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6214948154539359, enabled: true}
  - id: 273
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2449071875704416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5483041675572142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28725753016172456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7248609825710746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07056860207705662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9324506992127013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.420427771944327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42054788567620105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41494023800700064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49123411396288863, enabled: true}
  - id: 274
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03425274691687474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5483041675572142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5410459620993859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45777642938064633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5153568884695154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1378862715972522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.90052444101771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4165521824887308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2190292581428706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5597764696198133, enabled: true}
  - id: 275
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2449071875704416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8100924415922385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6733572191162492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7916341608610462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3952919532051276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455554055125191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6168080710111195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42054788567620105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2868290356880987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.028696367409990264, enabled: true}
  - id: 276
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5321396825658953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8517424229618027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3539839038458214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5788040970267554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20624846721208717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6214948154539359, enabled: true}
  - id: 277
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4802773510742939, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5483041675572142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7729637609863511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6336974837728429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24123344849199313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3518301541956943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0650792770493127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5912521482064108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5597764696198133, enabled: true}
  - id: 278
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0651828882258005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12091624948066815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5043136870246747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1737841315917212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9620691288562981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.042660677534117175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7670952368447406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9314221078145906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3097201393131204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5805805607974632, enabled: true}
  - id: 279
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.271692742990629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05137779649700924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6092600473984535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2722419858714114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8257396482556412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.375744325448075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12762230951684073, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1164998965767724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42885825003843614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9344058326588628, enabled: true}
  - id: 280
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9182862115094413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20610936963490634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28794488043864114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1809018585377251, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7547724103739459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8416480945059621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.90052444101771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28657000538050004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811297463551575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5092896333596526, enabled: true}
  - id: 281
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.225173025537247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09594132968995017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6723658836043416, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4241383597371364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8885458910426811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6045348582483381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6427553470221976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3780043966029285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
  - id: 282
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23642685157365245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7105282651005724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6613987201640658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31207578105587497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8257396482556412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2848921777060593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12762230951684073, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6733658175479325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17976093871133514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9344058326588628, enabled: true}
  - id: 283
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9367543060639414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9585668274836532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7916341608610462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6427021146760024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6168080710111195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7783524675920988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2868290356880987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865908491008182, enabled: true}
  - id: 284
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352746214022143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14270493961592928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.966544133667297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7710667905529658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0010733282989804915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811297463551575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1268569853151942, enabled: true}
  - id: 285
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4802773510742939, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5607535067407652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9921977457354293, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3494733599330306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2232757635064011, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.129308690704103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7414546293850107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0386391464873186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34825592926169796, enabled: true}
  - id: 286
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4802773510742939, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.036417241281137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7729637609863511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7704874643060038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24123344849199313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3032185490533643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2190292581428706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41816064226408933, enabled: true}
  - id: 287
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8991586978955513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.033770328621044954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3273158012659445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6839017527521644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0707562790100893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1378862715972522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1332770668689427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27757872677592443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6024805719231345, enabled: true}
  - id: 288
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05137779649700924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5635286035722786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9801319180035912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9949421638620297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04910892503088338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.513742289563539, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2363547607064418, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6930927797959832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48875322090290485, enabled: true}
  - id: 289
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6473916330131202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8370167381025044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9585668274836532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.331072853221426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7574693532860304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6973100858369445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28267181852137635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24289556524901812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38234130978800396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38228324895678245, enabled: true}
  - id: 290
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7876541133528694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2908498667631043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32150200666562206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5027840823792489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47090931538972874, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6824171577769236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5774143871266937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0067498615924555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11369995245652031, enabled: true}
  - id: 291
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.783122421007963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6014433090278654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9585668274836532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44422991151654734, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6484079950315578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6973100858369445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8863357953137427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08844489038039038, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38234130978800396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38228324895678245, enabled: true}
  - id: 292
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7479012403336578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5321396825658953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6338418243892112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9846161748737603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3518301541956943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2814520629210252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.534146287812658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
  - id: 293
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.783122421007963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8370167381025044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9585668274836532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12920097926490137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9656110800841802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.038414159142030835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.513742289563539, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17620081246836627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3275731937060663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38228324895678245, enabled: true}
  - id: 294
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2449071875704416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5483041675572142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6733572191162492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6764034926763446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623871270399059, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1021441910617402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6168080710111195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42054788567620105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24814401710508616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9384032894936352, enabled: true}
  - id: 295
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5710965798577461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9197672423240618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9585668274836532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9211116636817883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6427021146760024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.29003930485438456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21713613178898294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24289556524901812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28490676633880463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5500497981607326, enabled: true}
  - id: 296
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07730899593383009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5483041675572142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7729637609863511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7916341608610462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6427021146760024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24123344849199313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3518301541956943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42054788567620105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2190292581428706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5597764696198133, enabled: true}
  - id: 297
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5606965534350841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.036417241281137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7704874643060038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47365626605921274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.129308690704103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3032185490533643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48465354550185874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7239667679295129, enabled: true}
  - id: 298
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9928965705406643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2908498667631043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7673124278621268, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1809018585377251, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8257396482556412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9597100896832021, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20811358985817124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21258431341951758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38234130978800396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9344058326588628, enabled: true}
  - id: 299
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0651828882258005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12091624948066815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16493449160728602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1737841315917212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5470306569673533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7366279452893888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7670952368447406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9314221078145906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5147939862472395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5805805607974632, enabled: true}
species:
  - id: 0
    best_fitness: 2.8468067175749656
    last_improved: 1
    created: 0
    members: [200, 201, 202, 203, 204, 205, 206, 207, 208, 209, 210, 211, 212, 213, 214, 215, 216, 217, 218, 219, 220, 221, 222, 223, 224, 225, 226, 227, 228, 229, 230, 231, 232, 233, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244, 245, 246, 247, 248, 249, 250, 251, 252, 253, 254, 255, 256, 257, 258, 259, 260, 261, 262, 263, 264, 265, 266, 267, 268, 269, 270, 271, 272, 273, 274, 275, 276, 277, 278, 279, 280, 281, 282, 283, 284, 285, 286, 287, 288, 289, 290, 291, 292, 293, 294, 295, 296, 297, 298, 299]
    representative:
      id: 170
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.620216494569432, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.12091624948066815, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.773743189995032, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5740644802983792, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6484079950315578, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6880150138843988, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.8370290290198836, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9314221078145906, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5147939862472395, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5805805607974632, enabled: true}
champion:
  fitness: 2.8468067175749656
  generation: 1
  genome:
    id: 145
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7479012403336578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08456040336317128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6338418243892112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.028565433967294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8316227492753752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3518301541956943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2814520629210252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
history:
  - [0, 1.3598462469663368, 0.024982898226582485, 0.1755706327705922, 0, 85, 1, 6, 10, 0]
  - [1, 2.8468067175749656, 0.04240613044431091, 0.3126410292784676, 0, 145, 1, 6, 10, 0]
# checksum fnv1a64 09549ea5ae7a9fe4
