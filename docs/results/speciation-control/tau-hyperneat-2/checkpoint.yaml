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
  target_species: 5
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

rng: 8627696039672229926 16463910757085023268 4020942321034815438 3940588924980005990 4398027399512583562 10759989188446010897 7029512513496390121 5396156259001693338 9755027984851481026 4704439899725602055 12238662942638590272 12703584975902238264 10926319144247822295 1986181176146079663 4693226570955602374 1298496499213870717 16584256331856732705 492403563527388818 17854987488573521935 16784496587052039854 2235940279752524871 16262056047448820075 13990292917113262234 2173311177440217326 11884584608851781055 16141943769533955465 9619537857930546550 1588573260185562957 5298758549777853148 2029232389367250599 12972854410019241461 17393988784345361125 15800530520991356562 476200907559375888 10282661777759952566 16363406350544926388 17687106731520678662 5284470817401478193 14334897658974756318 5415861232186800167 15471388700536428638 1573615687697087955 11039554886743552516 10229727337947366394 14442531899176988506 16771267164964980371 15430669828062904016 3174913438830453577 6508675516102246257 15329182994315542510 532310681028030287 9264802510542961670 17935087964802620242 3072918327007183297 7565579333552575521 5796876416265514826 6019900501523545452 4018913831650257219 11820643482839848437 1704925103173835940 7750017727063991225 7133494498845359023 11387024101249917892 4800025226205976371 17034500740501987413 7491799828403173402 17355139336189801968 9274348235524463120 5206970006935123081 12566355743867633598 10393675931214839513 6506016535651959183 14255729743567035715 520834406409108657 9246274122530548845 7988700593007059711 17766483995795842264 7193383886781138745 3138452946235984644 8771316205824074421 1422322658043943351 1589676980139364851 11961493785761046170 17901732467505581977 17029864230559131341 13736594564723498142 10243625170642097582 15723630790438117203 14985771448260962824 10353066023780612594 6110913720070091290 13482462680589813368 16747380816207535800 14198124182440051070 7267647570109385985 5731464448762925585 145973800951117860 1099225816404574348 17055523846637562193 9921079381615746135 3898658438533557737 8856403431459286257 3945808963116887866 12121818636721388549 11883952680062767965 7328653325327121591 10518170972638602354 7751618458629333117 3502418179214664728 2754008431842513356 13791974507514807891 1692657187934315845 7593871095676957492 284028199209260264 13418106657893636407 18094989534646815581 2581964958055807882 6947910909427961956 7523478492150798353 14611142777350017798 16778044308963514933 6126826620183131606 18303388186404359900 2024092381136653458 14279603302802002709 9264534350286159484 10012840998230644966 7609156835368457353 7523321907629456840 6045972012148519857 16352746120961681311 13747288311551187736 4103457002995226973 3590753808700452372 3611451988405839936 15808254334708503811 8915223256896179708 8604964057317587899 17879846951931874749 3079703618006596438 9677854903705974065 4069693426630470254 9608410502394518432 8848763248935380666 2247087283623497898 6902624971215241259 7198445962108030498 2825171969486083545 7500236932575890355 16888805516915974351 1350161024357598252 16046248760748715752 12858597986141861208 14890933901009145859 11540008267667039811 4033662729289934941 7097344981577381055 11110862816616140919 11905781873293525438 6863213006735765313 6321195414321240403 7439941610615499093 957709032813262711 13673066366951186010 13856834179554523128 497393819521139847 2702657199980619080 17200155900267482910 7766587927833849049 9424091370353282643 8387953403076258417 13954377424091101846 3285880828508734976 1640981040416709385 14002629990216833270 8139211755534624098 10455281249265258798 11683175625557454854 10239670821148420794 15902802207394586274 16582788513979314115 6321431117698076340 12378338339585020249 15581140076341093040 10907133476522500843 10225159471543501229 15658681603243428571 9398033203857942476 13725772527027098669 15053503717552978696 16051752539142727537 5909259196021926113 18110512056254828287 15116594442453678767 9266227262802457391 17140489068097696644 9828479325024539565 15160854851172325541 180598743793360443 13629695112563175701 3529950536508831948 2843930728297133177 65542726910587019 595278151004190469 15886386312294549032 13974081694299751126 4174285468264355665 18113776821813073936 17239524264977316776 27844422536630175 9062560757276512065 16506096458026891309 4930354861721687951 15193291266238587747 6607822979691841690 16009278829307242666 7284170490385523854 4275867254063078079 10817275635808145035 7530559547699037316 15299943257537301915 17619607944793291390 11579229569548936066 5181486027203751813 12116635822259760361 1785886722659105927 15171889984069609899 3676068036495142103 662864717553191990 12388752902244667073 1811758227943617367 6761948795195187068 12180195615232315318 3139353181966458130 7206549372670452747 14172605790511199864 17545297168173363104 9640331099288099753 13786253272205378387 9192988155708656201 1085951299517408938 17866517446311688265 18398268543619120590 2838219950106087841 376426035936871220 9262887825568047457 15098937169833505459 5208185932596580203 2601777992807200899 2555113649470156557 7661050391141492917 5253231957541854969 1564768287147495805 1840442350157934708 14198663762948386596 5108185724504685037 18180918268625460785 4726631635918411805 17704670629008209890 18145988832625982635 4214277466671285716 10570599750176501920 17609910088439105143 849055606106571676 6376993277501676806 25216589893389737 16504968982946230900 7187266827370769430 3328021126918402311 10941765937977625653 6730379063635531707 7676597049129747967 5468541080790972055 13817210322334175071 970541652470918503 6961302808401954814 15060459931197110038 5874082614010613625 17344689976294115682 14594887421983046201 14547514870527508612 13701698216750593742 1531981685456077678 14975724064498573251 16552506928178780404 10141436554125293908 17628559688284615536 8124922572867317973 4681458849216979328 10972289167928077425 14435380687873617358 5397990858242228095 2045640552424465224 13625500525963474722 7588214566312078191 17089384055538194832 12585816897922344792 9958020699078502662 4545144425743534053 8329277464029326143 734678416956580079 18333290084770301187 6015201983997228710 12616521600821425471 7480488859209872260 7886284281180892207 18336657736723781046 5873962493251411637 3296998534972036456 1943119686546360237 15199458947113283174 2494684813619212366 108
next_genome_id: 10100
next_species_id: 97
threshold: 8.4
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 8, 21], [10, 5, 23], [11, 7, 25], [12, 8, 27], [13, 6, 29]]
  splits: [[0, 5, 10], [1, 8, 12], [3, 6, 13], [3, 8, 9], [4, 7, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2525495770420989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.588196672843749, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.758889046644734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466741287249122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2060727342508737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.214504393240761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4306051695833095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1920727320398562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9209993819665743, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.537852009094094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44388455244090763, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.351064584901428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6718106121461895, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7718288591893816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.710307898266636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7827228314300179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7213448607367208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040546077593352, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.01565982462727135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.924441360798601, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0211186050912047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.468265751295318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0301961191773334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5035407118224482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.258676171062175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8772594041048656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11711166842156473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3809339968648535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.351064584901428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9210450989805556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1344238883985092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.710307898266636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7827228314300179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4717912708358871, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1928596827374711, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40392108019917544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7287074064939796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24148596996962185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7414389365636805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6284229111940416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2632873532458184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34959725228154737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.512568044155829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03190623995452324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.7424528727698787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3330673563905884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3543739960416936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.770486494126791, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.21792494116185823, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.300969568406457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.710307898266636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2136070350352597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.395352534853009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6073185562831018, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16977732655136335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8978187885457294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11827065632039394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0177634288894235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26280974181450123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.221152622196439, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4306051695833095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9847151475106917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14506707753018377, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.611502810719418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.48127866852293844, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21644367236945916, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8557016040189459, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5902635797899274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3944173293830295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7349526963251927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9232032005893377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5731301816524605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40649809465380277, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9722143896133311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.602090818179015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25462019502041094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5420083944793235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26280974181450123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7005912373080956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7686894692731794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1634326846322437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5573406347847198, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.611502810719418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8661297631701884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8003212205344388, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5902635797899274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.359702907344718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7349526963251927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2417831683177096, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.941125551455344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5469559593537083, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9565575564839546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4267674415363736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0211186050912047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.468265751295318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3160313044224503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24127603790360808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12314860956247087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8903269514466259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5422100321650463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.611502810719418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8875384621062004, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.219964677054946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0504994496325604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.08201630603918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6032501924450269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4059822993787163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0935338053143093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7544278364780401, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40392108019917544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3722432495600947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9039145009797978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6541509095850697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5898323844545456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9187688341759094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6102442408890736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03190623995452324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2747370055537295, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6120792617555848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0478282257135405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45899858356376344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5902635797899274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.300969568406457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.710307898266636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.037441809787014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7236566134519102, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1446735688460819, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2525495770420989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.588196672843749, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02200200997123125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466741287249122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2060727342508737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.214504393240761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41837883544819443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37302098624771185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9209993819665743, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.537852009094094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.331541387861702, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44388455244090763, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.351064584901428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6718106121461895, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7718288591893816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.710307898266636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7827228314300179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7213448607367208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040546077593352, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9323027849687069, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.959068914325857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551646629678143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8362984467965868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3068625298482788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3775643028470457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4881200439956557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9847151475106917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4280533544232323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.095194650678985, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0342564970144705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7046426488536037, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6300202651154367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.08201630603918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6405928771135181, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.089833294008053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7791144199459503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03846518786320574, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40392108019917544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7287074064939796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9039145009797978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466741287249122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9902470234473245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1752685697006099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9045721668467515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5786708659636483, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03190623995452324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.336260780860676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.219817100842847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5547312221457787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5902635797899274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2781849674299754, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.710307898266636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3125664926737746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.395352534853009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1446735688460819, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.016653720356003487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7287074064939796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3593701525005657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14533408135695913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2060727342508737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36819885816484943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34959725228154737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0305513560177446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2010897145161201, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.229623875270575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3543739960416936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.219964677054946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7265919747998026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47176438963131995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.710307898266636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2136070350352597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.474689563316933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040546077593352, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6818055716503366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4267674415363736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1061024641910313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0177634288894235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2060727342508737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.864740448540241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12314860956247087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40089863107219953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4573146281204825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7618300402159289, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8311038649903084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4678047202450526, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7906142409927592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.219964677054946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6699828691016894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0693210244931055, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.683064800101199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6105116061755402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0935338053143093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5469213304260323, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40392108019917544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.959068914325857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06268263073156154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4944948050715867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5679711484362864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9227663016355139, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4306051695833095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9558663797605618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4280533544232323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8889119338795886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.481554742989597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6295659881523983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6776838560366666, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.08201630603918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.010726161759169905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.089833294008053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.395352534853009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5469213304260323, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1885087863371867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.959068914325857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40744628128432736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6541509095850697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3775643028470457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5002297209725701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4708133113531745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6351559436124146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.308013152157159, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.301018897232602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4237552898950825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0342564970144705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.770486494126791, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5788631988733537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.518552922383426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2919737436844262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5260478865593716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7435516266230466, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5469213304260323, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9722143896133311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.097617626986822, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12400655283906395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5420083944793235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2527525853465831, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7005912373080956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6144347610297928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3416388612624204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5573406347847198, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.611502810719418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8268307650922111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.922895250748407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5902635797899274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0962746422813074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44770502154506586, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1550607663990546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.283795163945721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1630154910035815, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9565575564839546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8092654394421275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0211186050912047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7824739079178378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8587244746301919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0019077933659878976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1225127038019671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6826093272933718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1634326846322437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3511616985976866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.675571954562595, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44388455244090763, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.530134208746957, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1747544054546222, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1791225169110597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6032501924450269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19125013193160087, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3804422473920597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7394675628742724, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16977732655136335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7287074064939796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11827065632039394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466741287249122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15106309418260433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12814754542565088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9847151475106917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7100347461919442, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.611502810719418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17731711776751008, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.421981264655759, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8557016040189459, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5902635797899274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.300969568406457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.710307898266636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3125664926737746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.283795163945721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40649809465380277, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5625397051312598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.924441360798601, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0211186050912047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0177634288894235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4306051695833095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.258676171062175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4903173645054715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21114637776871914, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.611502810719418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9735623754753504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21644367236945916, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8557016040189459, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6790391237435661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1344238883985092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7349526963251927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7827228314300179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.203178392159596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45568022795195817, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16977732655136335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.22079347051773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1061024641910313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6202964867942151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3160313044224503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1225127038019671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9847151475106917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1634326846322437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4280533544232323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.537852009094094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0342564970144705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6813235743765683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.936707901671046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1791225169110597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.010726161759169905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.089833294008053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3804422473920597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5469213304260323, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40392108019917544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.924441360798601, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06268263073156154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.31656588475093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.214504393240761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4306051695833095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9558663797605618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4280533544232323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11711166842156473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9735623754753504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18279706812662488, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5217034608076099, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6776838560366666, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2145880633953319, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6032501924450269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7827228314300179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3804422473920597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040546077593352, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16977732655136335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.959068914325857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0211186050912047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2175958856478022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0301961191773334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6243029201796424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.258676171062175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4903173645054715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4280533544232323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13720958336611933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3809339968648535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5088916508878594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9537097491908927, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1344238883985092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.010726161759169905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7827228314300179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0935338053143093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5469213304260323, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16977732655136335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.602090818179015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2231079285410339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9835818055514783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26280974181450123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.667962880916421, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4000945695694255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8903269514466259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6895666265334095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3279830065624513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.611502810719418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09092725424856662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0478282257135405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8557016040189459, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0504994496325604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3218067983947321, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.683064800101199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0939801820078203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0935338053143093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5469213304260323, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40392108019917544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38467286253949484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7963589468576123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.451811965456321, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.72010720703414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2771383331993333, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4549779642419466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9558663797605618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7982955097338669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7824891072779985, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3796353498847045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5217034608076099, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6776838560366666, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.08201630603918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10634576040633642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3542298598187119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.395352534853009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.386513696581701, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40392108019917544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38467286253949484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47114256636110846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4944948050715867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5679711484362864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.214504393240761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1605128142143633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9558663797605618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4280533544232323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1338804914134624, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3498552823403176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5217034608076099, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9935717301651774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.08201630603918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4475545883132252, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.599598914140248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.395352534853009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4673051355412179, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40392108019917544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38467286253949484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5851851558963177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4944948050715867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8595514912843303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.214504393240761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4306051695833095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9558663797605618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4280533544232323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1583640110145268, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.307212192653567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5217034608076099, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6776838560366666, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25545672426708266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4475545883132252, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.035762352255324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.395352534853009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4898885262499264, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9722143896133311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5216178283334316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12400655283906395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5420083944793235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26280974181450123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3960149605317573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4552595522006371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6144347610297928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.878748436687882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.374497219370325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7493731980715759, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0478282257135405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8557016040189459, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5902635797899274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0962746422813074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.683064800101199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47179318129598413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0935338053143093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2634327795846183, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40392108019917544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7287074064939796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9039145009797978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466741287249122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0166693273911207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5898323844545456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9187688341759094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5786708659636483, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6364783859338816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.999269319692333, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.219817100842847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45899858356376344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5902635797899274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6091088972126133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.710307898266636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3125664926737746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.395352534853009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1446735688460819, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9565575564839546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4893438229892657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.342066551529574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2884129380836732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5869402484529669, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8441250360566627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8903269514466259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1634326846322437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5422100321650463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.152616952607232, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.735533759488384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3834437222238154, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.219964677054946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.936707901671046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.518552922383426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6032501924450269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3405136847387904, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04021531064544681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5447351905092466, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.357972462897649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1826753913050694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1061024641910313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24821905987582138, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2060727342508737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3775643028470457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36819885816484943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8903269514466259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25897732123476896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6526925719514292, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.537852009094094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4237552898950825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2593488230206322, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6813235743765683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0504994496325604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.518552922383426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1512688727846534, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2353042642775698, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0935338053143093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05009410622069832, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0933286200638277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5397567076531985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05529195548972868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6541509095850697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2896986343419754, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7912019623415564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4708133113531745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6615541907390915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.308013152157159, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.301018897232602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4237552898950825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0478282257135405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.770486494126791, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0504994496325604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7691496043830275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0388215722285903, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5260478865593716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7435516266230466, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040546077593352, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40392108019917544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38467286253949484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2292290502006122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.468265751295318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9697980013664016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4306051695833095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6826093272933718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5422100321650463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.537852009094094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9639519129300549, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3498552823403176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5741163054935446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.936707901671046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8417033329260377, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6032501924450269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.30512121370435585, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3804422473920597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7544278364780401, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9722143896133311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.097617626986822, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1109505274356257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.146154720832968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5898323844545456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4708133113531745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4440417822669434, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.308013152157159, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.611502810719418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8268307650922111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.770486494126791, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5902635797899274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0962746422813074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.12382878943458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47179318129598413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.283795163945721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7544278364780401, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40392108019917544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11996988615675774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06268263073156154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4944948050715867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4306051695833095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3502821387930273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5786708659636483, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4280533544232323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.999269319692333, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6608241513565765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.219817100842847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45899858356376344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5902635797899274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.08201630603918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.31907608561450057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12783947286532427, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.395352534853009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040546077593352, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0933286200638277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.959068914325857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05529195548972868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8362984467965868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5934009112394207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1531441438785769, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4708133113531745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4280533544232323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.301018897232602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.713224781361797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0478282257135405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.770486494126791, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0504994496325604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.518552922383426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8076602859024565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5260478865593716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6482753034604385, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5469213304260323, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0933286200638277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.193840438264342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11827065632039394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.468265751295318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.40974919548063393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.80343236686418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4306051695833095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7089704729097561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4903173645054715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14506707753018377, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11711166842156473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3349814218886436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49366644767218504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4763269406103694, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5902635797899274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8527911481943218, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6032501924450269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7827228314300179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.283795163945721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.28682247013344225, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.016653720356003487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1826753913050694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6736920137343825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1433622682402197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2060727342508737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36819885816484943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8903269514466259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2633807219492879, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6526925719514292, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.537852009094094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4237552898950825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2593488230206322, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.219964677054946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0504994496325604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.518552922383426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8076602859024565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2353042642775698, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04021531064544681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040546077593352, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32005229491404497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.097617626986822, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02626467625452658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5420083944793235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5679711484362864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4306051695833095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6144347610297928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7432697598215798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3033310231135026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.10863057030559, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14047208865878869, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8268307650922111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5217034608076099, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6776838560366666, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0962746422813074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4475545883132252, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12783947286532427, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.395352534853009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7544278364780401, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16977732655136335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4267674415363736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1061024641910313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0177634288894235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2060727342508737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12314860956247087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.79930761451578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.878748436687882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4970894702721376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4237552898950825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5063426102972999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.219964677054946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0504994496325604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.08201630603918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.683064800101199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6105116061755402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6082432240957445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5469213304260323, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0464745010251348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1826753913050694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.758889046644734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.73630666411521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2060727342508737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.214504393240761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36819885816484943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1920727320398562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25897732123476896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6526925719514292, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.537852009094094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2593488230206322, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04851345753412728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6718106121461895, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7718288591893816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8076602859024565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2353042642775698, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7213448607367208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040546077593352, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4747206249424546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4267674415363736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05529195548972868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6541509095850697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2896986343419754, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5898323844545456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4708133113531745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6615541907390915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9466993866371253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.301018897232602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4237552898950825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0478282257135405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7469161345920843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0504994496325604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.08201630603918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.901416148003342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.579367845960008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.790367433334433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9562990261118346, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16977732655136335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.924441360798601, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1061024641910313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8362984467965868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2489218104559168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0301961191773334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4881200439956557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9847151475106917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4903173645054715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8683368781762875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.805244880125219, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9735623754753504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0342564970144705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6813235743765683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9210450989805556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.08201630603918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6032501924450269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7827228314300179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0935338053143093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5469213304260323, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9722143896133311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38467286253949484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12400655283906395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4944948050715867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5679711484362864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4306051695833095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6144347610297928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38835045881534913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.302060663017497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7824891072779985, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8268307650922111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8557016040189459, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6776838560366666, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.08201630603918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7349526963251927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12783947286532427, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9940330884870638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.206058419733708, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0933286200638277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.924441360798601, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0211186050912047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.468265751295318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9675165617498591, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.274432162818079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5035407118224482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.258676171062175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2185975765067587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8683368781762875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.301018897232602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.385792407831567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.596583052315501, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7347954909965089, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6055155171914415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8881177484271714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6032501924450269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5260478865593716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3804422473920597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1928596827374711, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16977732655136335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4267674415363736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.476119827391942, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0177634288894235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2060727342508737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12314860956247087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8903269514466259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4506575018323633, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.878748436687882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.6300452541946466, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4237552898950825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0791435805243319, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.219964677054946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9042406997256345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1118392773605903, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1950909020691403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2486408852973663, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0935338053143093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5469213304260323, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3973167561050033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9757941318378087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8513678284896737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9284958375093385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2060727342508737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8122733938266107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7005912373080956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1920727320398562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1753896919754278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.876916801200767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4789144002360928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.264072976562884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9593752932553976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7718288591893816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7349526963251927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7827228314300179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.283795163945721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.903115468083057, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14134350905636028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.22079347051773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0211186050912047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0177634288894235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3160313044224503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6842901278106793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9847151475106917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1634326846322437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5422100321650463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.537852009094094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.48127866852293844, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06530686577311506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7347954909965089, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5902635797899274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1791225169110597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7349526963251927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9199863936707007, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.283795163945721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1584121774617548, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3763173796055617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4267674415363736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1061024641910313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9694034495010044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2060727342508737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.414161747798092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21832070322103408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8903269514466259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.878748436687882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.611502810719418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4237552898950825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0478282257135405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2369568121574883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1903168489664029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.08201630603918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.683064800101199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7380261125542746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9485712810437759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5469213304260323, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16977732655136335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.588196672843749, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11827065632039394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0177634288894235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26280974181450123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3573575436340448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43607914891712674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49022227429629683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14506707753018377, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0296010405862734, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1595338400912816, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21644367236945916, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.351064584901428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8927651692490641, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7718288591893816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.710307898266636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7827228314300179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7213448607367208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8062929466645818, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0933286200638277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3722432495600947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35132042539856856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6541509095850697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8440373780359806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5898323844545456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4708133113531745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6615541907390915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.308013152157159, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.301018897232602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4237552898950825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0478282257135405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5024297409791552, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0504994496325604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.518552922383426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8076602859024565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5260478865593716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9904943569508476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5013220457874273, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.016653720356003487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1826753913050694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.758889046644734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6680744691090825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2060727342508737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4659063131332797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2948274697046578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3650386849412692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09589587806591732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6526925719514292, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.537852009094094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44388455244090763, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.351064584901428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05642118375519278, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1948819959422128, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8076602859024565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7350597171705087, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7213448607367208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9619558409561265, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36867726542198065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.170226781096952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1061024641910313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466741287249122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12314860956247087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9187688341759094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27641689578417405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.176878156438926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.860790628981344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.219817100842847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45899858356376344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5902635797899274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.08201630603918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7154096791894564, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3125664926737746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.395352534853009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5469213304260323, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40392108019917544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.22079347051773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.867444523048824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.468265751295318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3140175507876679, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3159597196501506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14382359527840172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5422100321650463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.537852009094094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44388455244090763, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7347954909965089, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.936707901671046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8054995960967464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5923417117841223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7767929839770074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.395352534853009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23865352847330754, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06310582329085287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6416630821046491, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05529195548972868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6541509095850697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3775643028470457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06818395622484252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9847151475106917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6615541907390915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33850302076156247, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.805244880125219, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.230665905067117, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0342564970144705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.869851356719352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6300202651154367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.08201630603918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9425159514793768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.089833294008053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0935338053143093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040546077593352, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9722143896133311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7287074064939796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8513678284896737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4533339430084462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0259607621386126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9847151475106917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5786708659636483, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5422100321650463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.999269319692333, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.219817100842847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45899858356376344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16630037013258425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8658260851640309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3053740959725472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9774832169104017, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7484547705511744, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7544278364780401, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12995228400890152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.434483860247842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.471767106670854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9712672876930688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.683667331227835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3775643028470457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4881200439956557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9847151475106917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4386597950661009, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.805244880125219, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9621443480797713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0342564970144705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6813235743765683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.140790452722326, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.08201630603918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.010726161759169905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.918041204271971, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5975640473831885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5469213304260323, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16977732655136335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4267674415363736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24148596996962185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466741287249122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0794616423291536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2632873532458184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8903269514466259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.512568044155829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.878748436687882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.611502810719418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4237552898950825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0478282257135405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.770486494126791, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0923643885693552, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.300969568406457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.683064800101199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6105116061755402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.395352534853009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6073185562831018, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3755025461284631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.22079347051773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8513678284896737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.468265751295318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3160313044224503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7005912373080956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9847151475106917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1634326846322437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5422100321650463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.876916801200767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.48127866852293844, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44388455244090763, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8557016040189459, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1903844246162798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3944173293830295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6032501924450269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26549233277271345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.283795163945721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7544278364780401, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0933286200638277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.924441360798601, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0211186050912047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.498424603984771, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.022038823169236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1557530420982176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34959725228154737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08368962053427653, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8683368781762875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33568492809934336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9735623754753504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2764334586030954, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7347954909965089, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9210450989805556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.300969568406457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6032501924450269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1436656612479092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.395352534853009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6073185562831018, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1567526692828896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7287074064939796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24148596996962185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466741287249122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9149309568633026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4676099978296997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2632873532458184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34959725228154737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.512568044155829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03190623995452324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.1409612592626948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3543739960416936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.770486494126791, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6681289003100336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.300969568406457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.710307898266636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2136070350352597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.395352534853009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6073185562831018, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16977732655136335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.924441360798601, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0211186050912047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.468265751295318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2258135154381986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8950157952834634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5335603743794953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9847151475106917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6018665008123865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4280533544232323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11711166842156473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0342564970144705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6813235743765683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6300202651154367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1344238883985092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38349138077109113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5753110667052137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2233466222819449, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5469213304260323, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3614336519151411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7287074064939796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9039145009797978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6440954091620834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5616466778007678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6457374169185237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23245648472827735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6144347610297928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5786708659636483, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03190623995452324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.611502810719418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.219817100842847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45899858356376344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5902635797899274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.300969568406457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7349526963251927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47179318129598413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9110145302690558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7544278364780401, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9722143896133311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9032393250324582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8098205137973304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6541509095850697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5353741594184074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7005912373080956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4708133113531745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11459837734377365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.308013152157159, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.990764003904329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4237552898950825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0478282257135405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8557016040189459, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07550460973133144, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0962746422813074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7349526963251927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8310407388088177, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.283795163945721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040546077593352, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2852170410505787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.736403699687481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20708433688331807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466741287249122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8387968161652802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17213486888391488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1225127038019671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10979430731786766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1634326846322437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03190623995452324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4094338862580815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.276017219604447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05263320254924975, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45899858356376344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5902635797899274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1791225169110597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6032501924450269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3125664926737746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3804422473920597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3698105391924263, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4957546255619485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10692021458601686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.046453391633237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6509915377194855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4437295433594075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7757402405955638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0480734372525706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7428064378662782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08129309369252613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23091376045478346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028328288918514757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5474897973913448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7448734600335722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7042346563194091, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03653437515676172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6863182606290759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.597421648776905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6238696684530731, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.559336328578666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6626316067155679, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4957546255619485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10692021458601686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.046453391633237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6509915377194855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1398427840150607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7757402405955638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0480734372525706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1450156880068998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08129309369252613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23091376045478346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028328288918514757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5474897973913448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7448734600335722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7042346563194091, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03653437515676172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6863182606290759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03445618221190383, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2688948555266644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10431310161173568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6626316067155679, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725372687690619, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0584279009610476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.046453391633237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24120495794378996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.338023226672282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9487462107500259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3244403466153418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16237130848923897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25412564950748195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2780164597073805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2801794745042747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.029311302130811012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.474728115017147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0563730061654129, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15748868028181795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27071027074795206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6443928804232977, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7951164507134023, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.000823556131474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9149190203476123, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4957546255619485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10692021458601686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.046453391633237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3807283571448323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8370105582915541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7757402405955638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.223116397377143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7428064378662782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8268523018840316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23091376045478346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42472613466700393, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.674219643939443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10162115379207348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7042346563194091, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03653437515676172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6863182606290759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.597421648776905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.30726520057813433, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.559336328578666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3818954479721359, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4957546255619485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4015516140786772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.046453391633237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24120495794378996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9483644741665143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7757402405955638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3244403466153418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16237130848923897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1403278576146956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23091376045478346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028328288918514757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.655123163168947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5979805620668734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7042346563194091, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03653437515676172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2872070194329803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.193175950541959, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5266717798785021, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10431310161173568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5572547287062748, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.819802695250881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9137178463714535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.906255006096866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8911004410691993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5328724146205424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9487462107500259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4031576811076336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5627205810917187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1403278576146956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.498311575214599, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18801263419248754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14434042269805603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2064687552265285, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5512359988761166, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2756112918743885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40847236988180274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1885426747082195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1500836126032483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.000823556131474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.44163808714916847, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4957546255619485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4015516140786772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.6635906058962915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6509915377194855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.378468996191499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4546876518024414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2997205773014817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1450156880068998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08129309369252613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6175858767377227, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028328288918514757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1869419316040095, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4677408642002707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.027641434541907817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03653437515676172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8293083992864572, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2990835831162963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6238696684530731, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10431310161173568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5572547287062748, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4957546255619485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9137178463714535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.046453391633237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24120495794378996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4874679746146169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7757402405955638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3244403466153418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7037627622531387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1403278576146956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23091376045478346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18801263419248754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7364641258184084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.474728115017147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6510278525713226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0675050124940082, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38733525717058476, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16203970277211577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5266717798785021, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9310728827517258, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6150933093080688, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7671478385421943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9137178463714535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.046453391633237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24120495794378996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7398390475045573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9487462107500259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3244403466153418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29365334547339156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1403278576146956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23091376045478346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6377859547233913, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14434042269805603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40320592237768116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6510278525713226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2756112918743885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40847236988180274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1885426747082195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5266717798785021, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9890902304855653, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9149190203476123, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8096254858038355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9137178463714535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6361095444106419, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6305120150506694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.107100640443117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7757402405955638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9250928205554254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3860421617549536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4081872441304855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.705897412207608, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08787326470725737, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.029311302130811012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0495247014946858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5512359988761166, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08562644500404201, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05861826036468021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6443928804232977, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14666533881827581, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1410006997837054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13374276523887724, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4957546255619485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.478662895701639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.046453391633237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6509915377194855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.107100640443117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44445020480773156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.062060590748562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7428064378662782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08129309369252613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2966387876959668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14512624323114293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3767562687693267, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7448734600335722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5512359988761166, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4040179311944008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1893081459732397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.597421648776905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7444463885420742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5950560565290236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6626316067155679, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8096254858038355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10692021458601686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.635210613680667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6462396347918159, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.126409172905562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44445020480773156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46844653530612057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7289312529861719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7679009527273336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5307886122658965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028328288918514757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.332720302635674, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5093668922191807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7042346563194091, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03653437515676172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27071027074795206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.597421648776905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7444463885420742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10530721610689331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6626316067155679, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9635900274411423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9137178463714535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.046453391633237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42411253341919136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3933519592546586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7757402405955638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3244403466153418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6187478587578712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2525047117730206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23091376045478346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15911554909110615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14434042269805603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08752341536416613, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.772348080165175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2756112918743885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05861826036468021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1885426747082195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14666533881827581, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1410006997837054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4847407205515315, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5012144903081475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9147619074586181, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.046453391633237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6509915377194855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4437295433594075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5838045280821978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8424155727568508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1450156880068998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7512665937955976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5040883066713087, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028328288918514757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5474897973913448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7448734600335722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7042346563194091, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6022488365599418, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0811633750946543, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8676427428740269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5266717798785021, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10431310161173568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9149190203476123, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.819802695250881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0584279009610476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.906255006096866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04321732862697891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.107100640443117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9681753362941519, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4031576811076336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34791154815402425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25412564950748195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.362743664411485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6617589715358809, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.029311302130811012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4675178886422202, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5512359988761166, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15748868028181795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27071027074795206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6443928804232977, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1500836126032483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6976088648440378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9840975364305802, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4957546255619485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10692021458601686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.046453391633237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24120495794378996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1130990062373844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7757402405955638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3244403466153418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7428064378662782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8369013450540823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23091376045478346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028328288918514757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5474897973913448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2087270169976685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.162193017037091, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03653437515676172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40847236988180274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.597421648776905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6238696684530731, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.559336328578666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6626316067155679, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4957546255619485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4015516140786772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.215938011148864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6509915377194855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4437295433594075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.086733465018608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8424155727568508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1450156880068998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8226572869249088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06440079431448864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028328288918514757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5474897973913448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7448734600335722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.142553453930767, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44447489676902163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6863182606290759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17773410517709765, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6238696684530731, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10431310161173568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6626316067155679, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4957546255619485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9137178463714535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.6635906058962915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.526780943399341, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3933519592546586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3789007652502576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9868096601221068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7037627622531387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08129309369252613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.705897412207608, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5199200791762434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18168060936181563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6465636237006269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7042346563194091, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03653437515676172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6863182606290759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3613402669415501, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8617056003652606, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8150735532457409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3935458346457656, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06827020680455376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10692021458601686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.543929004661387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6305120150506694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3933519592546586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0984590916700259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0480734372525706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7428064378662782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.119402859259169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23091376045478346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15911554909110615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.024683489843014106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0300954778566007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.09907934670785801, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03653437515676172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6863182606290759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6631550596448236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5496217422523562, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8645896806500555, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6626316067155679, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38485527289476185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9137178463714535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.401375395692724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6305120150506694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7240453627682744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6400548757167996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3491016718434736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1684229455997623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6797280863166486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7590635758078546, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5637539064494383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.024683489843014106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4059701289922422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6510278525713226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.805543790353491, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05861826036468021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6631550596448236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1500836126032483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8645896806500555, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7771672458940125, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.819802695250881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0584279009610476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.416822965654637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6509915377194855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4437295433594075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0586992146014138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7669028522075015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1450156880068998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08129309369252613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.362743664411485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028328288918514757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.029311302130811012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4675178886422202, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5512359988761166, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03653437515676172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7792055620089837, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6443928804232977, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1500836126032483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42619491425179573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5572547287062748, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.819802695250881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0584279009610476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.906255006096866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04321732862697891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4437295433594075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6400548757167996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4031576811076336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1450156880068998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08129309369252613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13051722660355836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028328288918514757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5474897973913448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4675178886422202, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7042346563194091, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15748868028181795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27071027074795206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17773410517709765, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7659045157305564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.38285124334922394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5572547287062748, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0407841735091221, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9137178463714535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.6635906058962915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5925563661480443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3933519592546586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7757402405955638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9250928205554254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.517834760702621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08129309369252613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.705897412207608, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028328288918514757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6482715554302068, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6465636237006269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7042346563194091, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7170316449484355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6863182606290759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.26354172233225337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19305790678948265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10431310161173568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5572547287062748, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.819802695250881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06697734374335673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.906255006096866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0015379718449895913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.107100640443117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6400548757167996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4031576811076336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22126489981340325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6827134597547715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7590635758078546, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4548748426530788, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18961663455437328, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.820469662395838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8970295207238168, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21592639774025912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4640392782914853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.491450783300547, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1500836126032483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6976088648440378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14198881951419273, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8096254858038355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9137178463714535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.635210613680667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24120495794378996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.493786537597525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6328313649010027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3244403466153418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3860421617549536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1403278576146956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23091376045478346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08787326470725737, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.029311302130811012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0495247014946858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13579445447141025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15748868028181795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1682217526562424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6443928804232977, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5266717798785021, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7593095191935391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9149190203476123, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.819802695250881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0584279009610476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.906255006096866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04321732862697891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.107100640443117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6400548757167996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4031576811076336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1684229455997623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47438361628060455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.362743664411485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4548748426530788, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.029311302130811012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4644169222512755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5166191024626989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6059904421364468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27071027074795206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6443928804232977, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1500836126032483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6976088648440378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9840975364305802, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4957546255619485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4015516140786772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.6635906058962915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6509915377194855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3933519592546586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7757402405955638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8424155727568508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9645109079888896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15745231008372815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4407823308900185, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3370179034045705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20903595194633984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6465636237006269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6510278525713226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03653437515676172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6863182606290759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03804185398880011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14666533881827581, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1410006997837054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5572547287062748, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.819802695250881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0584279009610476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.906255006096866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04321732862697891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.107100640443117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6400548757167996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2293792616926824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1684229455997623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25412564950748195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.362743664411485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4548748426530788, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.029311302130811012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4675178886422202, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5512359988761166, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15748868028181795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27071027074795206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6443928804232977, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1500836126032483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6976088648440378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9840975364305802, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06827020680455376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0584279009610476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.401375395692724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04321732862697891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0400226382139244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6400548757167996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.173453331206388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3393628227830806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25412564950748195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.362743664411485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4548748426530788, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05518177029607241, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4675178886422202, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6510278525713226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4746198483814599, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05861826036468021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.847143384421748, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6238696684530731, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3375667286585113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9840975364305802, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4957546255619485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.878060444597899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.906255006096866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.236957590202525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.107100640443117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6400548757167996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.738147809872024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1450156880068998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5368902410930316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.362743664411485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3917449944604774, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4426993986998324, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7448734600335722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5512359988761166, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15748868028181795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27071027074795206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5313337734552304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3799342846557927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10431310161173568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1554186702792004, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4889554780929085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9137178463714535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.6635906058962915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6462396347918159, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.107100640443117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3516609927987592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46844653530612057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2998481283540955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08129309369252613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23091376045478346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08787326470725737, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.029311302130811012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21421619841952944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.32067045098645863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15748868028181795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27071027074795206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0637732570064935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6238696684530731, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10431310161173568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13374276523887724, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8096254858038355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8053834236773677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.677890406900969, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6462396347918159, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8170000159757556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44445020480773156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8200562182205172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3860421617549536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7679009527273336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.705897412207608, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0017993746616553064, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.029311302130811012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0495247014946858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5512359988761166, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03653437515676172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6863182606290759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17773410517709765, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7444463885420742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10431310161173568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5572547287062748, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8149400621402612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9137178463714535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.906255006096866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6305120150506694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3933519592546586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7757402405955638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9250928205554254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1684229455997623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08129309369252613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4678989364513335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5232108341973368, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47661633580110396, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4675178886422202, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5512359988761166, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15748868028181795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05861826036468021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8959243772209975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14666533881827581, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1410006997837054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.63170234430512, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38485527289476185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5575821040930531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.557647851732424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5177713436415841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3933519592546586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0984590916700259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.173453331206388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7037627622531387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25412564950748195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7590635758078546, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028328288918514757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.024683489843014106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.233510371449632, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6510278525713226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25222451050349115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4640392782914853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2769816739120823, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1500836126032483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8645896806500555, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08905713974237355, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4957546255619485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10692021458601686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.046453391633237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24120495794378996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4855020125208274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2229369847039162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7384547613144301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7428064378662782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08129309369252613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23091376045478346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2212554655561066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14434042269805603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.474728115017147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7042346563194091, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03653437515676172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40847236988180274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.597421648776905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6238696684530731, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.817997264983958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9149190203476123, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38485527289476185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.518750933722682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.308662966037054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0015379718449895913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7240453627682744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18123585884269333, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9784461940724085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1684229455997623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25412564950748195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7590635758078546, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028328288918514757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6063685627648128, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5538045479782496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8970295207238168, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.805543790353491, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4640392782914853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9376758549654243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1500836126032483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5950560565290236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14198881951419273, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8824007097872677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9137178463714535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.6635906058962915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6509915377194855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4437295433594075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44445020480773156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3129381551073044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9755204188430111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.03497863600909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23091376045478346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08787326470725737, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.029311302130811012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0495247014946858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5512359988761166, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15748868028181795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6863182606290759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.114112537482384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5300478800264457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5950560565290236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9967075083266046, enabled: true}
species:
  - id: 67
    best_fitness: 10
    last_improved: 80
    created: 65
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10058, 10059, 10060, 10061, 10062]
    representative:
      id: 9950
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9722143896133311, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.5622059904482104, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9039145009797978, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.646151571780627, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.2060727342508737, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.081262714459939, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7005912373080956, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6826093272933718, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6615541907390915, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5422100321650463, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 3.044992973724033, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.029857340566245, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.2989621966843796, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.008077921480345, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0504994496325604, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.5998856214516186, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8210956465763363, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.04983714309916626, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.784641963491455, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.040546077593352, enabled: true}
  - id: 95
    best_fitness: 8.375803246125079
    last_improved: 97
    created: 94
    members: [10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9967
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8096254858038355, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5508684744585266, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -5.313199691002128, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6509915377194855, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0182461927233617, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7757402405955638, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0480734372525706, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7428064378662782, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.26747141791748336, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.21784048263381117, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.028328288918514757, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.029311302130811012, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8121694477063373, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8085572313592952, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.03653437515676172, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.416847527083665, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.7274556794255849, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6238696684530731, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5392122690392521, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6626316067155679, enabled: true}
  - id: 96
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10057]
    representative:
      id: 10057
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.0933286200638277, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.924441360798601, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.0211186050912047, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.498424603984771, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7729720594551854, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.022038823169236, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.1557530420982176, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.34959725228154737, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.08368962053427653, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8683368781762875, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.33568492809934336, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9735623754753504, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2764334586030954, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7347954909965089, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9210450989805556, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.300969568406457, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6032501924450269, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.1436656612479092, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.395352534853009, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6073185562831018, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 364
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9505179127841284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4140905011893832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4423330143294475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2911587683012993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07135994348314995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38520738115715303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14495672399000292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13976505968423725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43799975612248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3651595359940567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17154586084360804, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5596340443068668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.349742825605563, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45439233464645806, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2720169447932437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5089739935068005, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19725879635232202, enabled: true}
history:
  - [0, 4.380293030791585, 0.06075749733430352, 0.46556838616584467, 0, 67, 5, 6, 20, 0]
  - [1, 8.990235977531974, 0.1890240538972095, 1.0395104099106236, 0, 181, 7, 6.3, 20, 0]
  - [2, 8.990235977531974, 0.1749422781731888, 1.0212710821862887, 0, 200, 5, 6.3, 20, 0]
  - [3, 10, 0.3677002637666791, 1.6382634321735985, 0, 364, 5, 6.3, 20, 0]
  - [4, 10, 0.5871926708454857, 1.837455931894349, 0, 400, 4, 6, 20, 0]
  - [5, 10, 1.0366120424879255, 2.2050607504926227, 0, 500, 5, 6, 20, 0]
  - [6, 10, 1.2575389209910792, 2.4092301148719675, 0, 600, 5, 6, 20, 0]
  - [7, 10, 1.0819649224153551, 2.0827064524972023, 0, 700, 8, 6.3, 20, 0]
  - [8, 10, 1.307158647318751, 2.2507318365034905, 0, 800, 6, 6.6, 20, 0]
  - [9, 10, 1.1965323825384446, 2.210389515629644, 0, 900, 5, 6.6, 20, 0]
  - [10, 10, 1.429401699173054, 2.4870400492167, 0, 1000, 6, 6.8999999999999995, 20, 0]
  - [11, 10, 2.0682259929302758, 3.0965155908124737, 0, 1141, 4, 6.6, 20, 0]
  - [12, 10, 1.5575665412617097, 2.408421669376114, 0, 1274, 5, 6.6, 20, 0]
  - [13, 10, 1.6982167364827025, 2.9168484999400217, 0, 1326, 6, 6.8999999999999995, 20, 0]
  - [14, 10, 1.3804333617195637, 2.7005282073684236, 0, 1423, 5, 6.8999999999999995, 20, 0]
  - [15, 10, 1.5011129168987916, 2.8023961244207496, 0, 1518, 6, 7.199999999999999, 20.01, 0.01]
  - [16, 10, 1.4236286889029526, 2.442105005542819, 0, 1610, 6, 7.499999999999999, 20.01, 0.01]
  - [17, 10, 1.4387810315433733, 2.3504809369705457, 0, 1700, 7, 7.799999999999999, 20.01, 0.01]
  - [18, 10, 1.5286696500861896, 2.4601476299218645, 0, 1800, 6, 8.1, 20.05, 0.05]
  - [19, 10, 1.7292174099720201, 2.316159900293008, 0, 1900, 5, 8.1, 20, 0]
  - [20, 10, 1.899352212812288, 2.485211760706382, 0, 2000, 5, 8.1, 20, 0]
  - [21, 10, 1.7106599090013932, 2.4642144242460082, 0, 2100, 5, 8.1, 20, 0]
  - [22, 10, 1.9003235068084263, 2.4096055108121526, 0, 2200, 4, 7.8, 20, 0]
  - [23, 10, 1.3037747123131798, 2.085287643062109, 0, 2300, 4, 7.5, 20, 0]
  - [24, 10, 1.6306037411604313, 2.7735143451922473, 0, 2425, 5, 7.5, 20, 0]
  - [25, 10, 1.5144294940567908, 2.4567166313806243, 0, 2531, 3, 7.2, 20, 0]
  - [26, 10, 1.4423181843096409, 2.2997793885029276, 0, 2600, 4, 6.9, 20, 0]
  - [27, 10, 1.5412523980270192, 2.3537045531803162, 0, 2700, 7, 7.2, 20, 0]
  - [28, 10, 1.7663868031144299, 2.4731122815559377, 0, 2811, 3, 6.9, 20, 0]
  - [29, 10, 1.2418696005049796, 1.7613125593215548, 0, 2900, 6, 7.2, 20, 0]
  - [30, 10, 1.5943387223406476, 2.182849707316409, 0, 3000, 6, 7.5, 20, 0]
  - [31, 10, 1.5065345257126739, 2.1693741476339765, 0, 3100, 3, 7.2, 20, 0]
  - [32, 10, 1.197455185055607, 1.9801505259742178, 0, 3200, 2, 6.9, 20, 0]
  - [33, 10, 1.3127565205125997, 2.050218511495575, 0, 3300, 6, 7.2, 20, 0]
  - [34, 10, 1.356784416577568, 2.207254083697522, 0, 3400, 5, 7.2, 20.01, 0.01]
  - [35, 10, 1.1031403339929398, 1.9189318532074795, 0, 3500, 5, 7.2, 20.01, 0.03]
  - [36, 10, 1.8796076004048503, 2.286638531726302, 0, 3600, 5, 7.2, 20, 0.02]
  - [37, 10, 1.6681794075188683, 2.457097236221904, 0, 3700, 3, 6.9, 20, 0]
  - [38, 10, 1.7958115004087798, 2.426702437372181, 0, 3800, 4, 6.6000000000000005, 20, 0]
  - [39, 10, 1.4128637376358302, 2.1503710948037216, 0, 3900, 5, 6.6000000000000005, 20, 0]
  - [40, 10, 1.8240517300024803, 2.6515232381142755, 0, 4073, 7, 6.9, 20.01, 0.01]
  - [41, 10, 1.9312164553594051, 2.7054382185621053, 0, 4149, 5, 6.9, 20, 0]
  - [42, 10, 2.229921698292298, 3.0782339494865836, 0, 4251, 6, 7.2, 20, 0]
  - [43, 10, 1.6871192180291892, 2.36620438660054, 0, 4344, 5, 7.2, 20, 0]
  - [44, 10, 2.217546404452654, 2.6745180097528554, 0, 4459, 6, 7.5, 20, 0]
  - [45, 10, 1.3298565413126706, 2.3468808028683203, 0, 4559, 6, 7.8, 20, 0]
  - [46, 10, 1.898850834435118, 2.4137523686748388, 0, 4659, 5, 7.8, 20, 0]
  - [47, 10, 2.075173910256648, 2.5597200858846443, 0, 4760, 6, 8.1, 20, 0]
  - [48, 10, 1.6426200511993416, 2.3892306175922893, 0, 4862, 6, 8.4, 20.01, 0.01]
  - [49, 10, 1.3895154057847725, 2.09465037816738, 0, 4965, 7, 8.700000000000001, 20.09, 0.08]
  - [50, 10, 1.5635605884103179, 2.3338068798171356, 0, 5041, 6, 9.000000000000002, 20.04, 0.02]
  - [51, 10, 2.135411142691458, 2.8305029690018686, 0, 5140, 6, 9.300000000000002, 20.14, 0.07]
  - [52, 10, 1.7912024506614734, 2.695270597441607, 0, 5230, 5, 9.300000000000002, 20.62, 0.31]
  - [53, 10, 1.4224464790746467, 2.2754550801478435, 0, 5300, 5, 9.300000000000002, 20.52, 0.26]
  - [54, 10, 1.508812466900806, 2.0844283318170116, 0, 5400, 5, 9.300000000000002, 20.12, 0.06]
  - [55, 10, 1.5216490354900276, 2.4010620572118273, 0, 5500, 5, 9.300000000000002, 20.08, 0.04]
  - [56, 10, 2.2292795214991084, 2.94590416968623, 0, 5600, 3, 9.000000000000002, 20.04, 0.02]
  - [57, 10, 1.460650102939747, 2.6342294361295435, 0, 5700, 3, 8.700000000000001, 20, 0]
  - [58, 10, 1.577094323031001, 2.430329911202898, 0, 5800, 3, 8.4, 20.01, 0.01]
  - [59, 10, 1.5589843138376307, 2.360265455989462, 0, 5900, 4, 8.1, 19.98, 0]
  - [60, 10, 1.6467515893987406, 2.6012474165787163, 0, 6000, 3, 7.8, 19.94, 0]
  - [61, 10, 1.3903365642086374, 2.450096226639047, 0, 6100, 7, 8.1, 20, 0]
  - [62, 10, 1.6906045346859384, 2.7758124645315734, 0, 6206, 6, 8.4, 20, 0]
  - [63, 10, 1.2667529724895195, 2.3523141894816932, 0, 6300, 7, 8.700000000000001, 20, 0]
  - [64, 10, 1.405396474442388, 2.510078577748443, 0, 6400, 5, 8.700000000000001, 20, 0]
  - [65, 10, 1.906672121322494, 2.476811772078418, 0, 6500, 5, 8.700000000000001, 20, 0]
  - [66, 10, 1.9892363322640887, 2.9392520559025304, 0, 6622, 5, 8.700000000000001, 20, 0]
  - [67, 10, 1.7527110371799, 2.414950422045696, 0, 6717, 4, 8.4, 20, 0]
  - [68, 10, 1.8598437576276092, 2.6120806164663612, 0, 6800, 4, 8.1, 20, 0]
  - [69, 10, 1.5621810818359736, 2.385284771216667, 0, 6900, 4, 7.8, 20, 0]
  - [70, 10, 1.689777104391498, 2.5529682639111257, 0, 7000, 5, 7.8, 20, 0]
  - [71, 10, 1.4961497045570697, 2.158287260246145, 0, 7100, 6, 8.1, 20, 0]
  - [72, 10, 1.8632999482079275, 2.65795767660377, 0, 7200, 7, 8.4, 20, 0]
  - [73, 10, 1.7512135613940212, 2.4779427256508306, 0, 7300, 5, 8.4, 20.01, 0.01]
  - [74, 10, 1.7033431739443037, 2.4459352705700046, 0, 7455, 3, 8.1, 20.02, 0.02]
  - [75, 10, 1.6684250027869192, 2.3126362382480683, 0, 7570, 4, 7.8, 20, 0]
  - [76, 10, 1.8417883971536937, 2.510034784861807, 0, 7644, 5, 7.8, 20, 0]
  - [77, 10, 2.089063296200116, 2.5954881189060535, 0, 7729, 6, 8.1, 20, 0]
  - [78, 10, 1.720124103072281, 2.555541395506948, 0, 7830, 6, 8.4, 20, 0]
  - [79, 10, 1.668370210838542, 2.354336429869439, 0, 7915, 8, 8.700000000000001, 20, 0]
  - [80, 10, 1.966083982455058, 2.4829456111234367, 0, 8009, 6, 9.000000000000002, 20, 0]
  - [81, 10, 1.7161232930885129, 2.2777011359640054, 0, 8100, 7, 9.300000000000002, 20, 0]
  - [82, 10, 2.114646305401381, 2.4133106421017994, 0, 8200, 5, 9.300000000000002, 20, 0]
  - [83, 10, 2.0912402882376218, 3.1247039730869544, 0, 8300, 6, 9.600000000000003, 20, 0]
  - [84, 10, 1.6292036636561995, 2.505494464135814, 0, 8400, 4, 9.300000000000002, 20, 0]
  - [85, 10, 1.432639807643366, 2.1274989552452093, 0, 8500, 6, 9.600000000000003, 20, 0]
  - [86, 10, 1.5522973063932861, 2.241208723875848, 0, 8600, 5, 9.600000000000003, 20, 0]
  - [87, 10, 1.7631177929976376, 2.2119460693251454, 0, 8700, 4, 9.300000000000002, 20, 0]
  - [88, 10, 1.4071558686373173, 2.2197866946409897, 0, 8800, 6, 9.600000000000003, 20, 0]
  - [89, 10, 1.483374822701626, 2.2333281425413, 0, 8900, 6, 9.900000000000004, 20, 0]
  - [90, 10, 1.7548924979921108, 2.434514759413328, 0, 9000, 8, 10.200000000000005, 20, 0]
  - [91, 10, 1.8499825933893543, 2.892525141992528, 0, 9100, 6, 10.500000000000005, 20, 0]
  - [92, 10, 1.6866096948691773, 2.645743981606781, 0, 9200, 5, 10.500000000000005, 20, 0]
  - [93, 10, 1.3850093946685593, 2.3766563610809275, 0, 9300, 5, 10.500000000000005, 20, 0]
  - [94, 9.934293922496739, 1.791774727559339, 2.6748021017927965, 0, 9447, 4, 10.200000000000005, 20, 0]
  - [95, 10, 1.2239910135398646, 2.170591096274239, 0, 9540, 2, 9.900000000000004, 20, 0]
  - [96, 10, 1.2771986150171626, 2.294910955847976, 0, 9600, 2, 9.600000000000003, 20, 0]
  - [97, 10, 1.2397392149667084, 2.2602073617651057, 0, 9700, 2, 9.300000000000002, 20, 0]
  - [98, 10, 1.342406157301089, 2.195433904055584, 0, 9800, 2, 9.000000000000002, 20, 0]
  - [99, 10, 1.3195600167512342, 2.156281437070453, 0, 9900, 2, 8.700000000000001, 20, 0]
# checksum c5381e51bcf9a21b
