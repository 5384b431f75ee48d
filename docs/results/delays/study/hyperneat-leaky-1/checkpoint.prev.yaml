taugait_checkpoint: 1
generation: 53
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

rng: 10527305480914962084 14589994172838360407 13807029088525942995 11545051682849458246 14163150741144262141 10140164264302662659 10906572967920106 9768021314002683446 13430864560066627544 11634813984244832343 9471401681365003575 7997537605901257841 8146520446119081387 5191016511932843157 9161406124595600793 7632783308685096205 12737542213894149791 2094209506560424310 5338895541117853546 7289024562191462208 1311542213815004473 5315775999199945338 5073643439355549021 696273767667187464 17022933692774473141 17087708160598745637 6134268865195972192 2646957873103498074 13665815757620343282 15702281635301846995 15449207133353435744 15329291344190601651 1971223411229551902 694832353147669920 16932392591256255769 4615263297369927880 2176446526157046819 2077345547896497640 12514094346619196866 5232949851026701858 14432461281574239836 13150038339163302530 16908182014199065653 17709356206877915324 16098856853856907723 5328515688102364742 8849630929640145106 16334620286223757124 777232675504334395 3444328989031451112 13244798657209726308 11098233245654967554 13342873748161459756 17033263356125331216 1117951991580335861 3214718674964502952 11816121090627404227 7516270247867759566 15183091450344610813 13369538333503347146 12387160083048340231 14925179570726489494 13574921083458173182 14979320791828660351 13598087890560868138 4329466070805385404 3295720291419772556 9247307714072799918 15250425365955704756 15874233090595728858 17163453969080034221 11372887727854041928 17099637387051006742 3605152543006085559 8185123685025286545 16244680708483036884 10841518557077324452 10580997207564437967 8014942471506694787 5309490332787423461 17155167330160777656 14286273716634233453 14788646380589222158 17292155911477080067 15293583844012904363 2451851602662832432 10349201244625791484 4246379290337409850 8257400303916697480 16828643027532330631 15191074051409117864 16939601456028093325 14609212642420289106 10626659891672457407 5212891833164771995 17882677594387277180 15245489220042552295 3991635757532544909 16866512644887455786 16057861747427746950 17224927448373960699 6131896721528058116 12895131718121349291 7171588615002337488 2910242793587758859 7188089721815480041 18027222866753628393 12905326901961011597 13909341023701116452 14615281051102480384 2503059008313502176 9137425631648550926 9760172372773482380 5597226054525202008 16520530389572684152 9399121140468204807 2142011196356912252 3060330390808295382 18287892043712308335 5114917651297301232 17801566793100559506 15481520607909071858 17437153269552372718 4765975487746123423 17859550419371859476 16573997273424362068 3258504537815721649 10415866410632970615 17921720595956068427 13208320833938082271 2556453540333799980 12198150567233870179 421331595756362750 2716038460650659652 10416093118873880042 4691316802587215171 16254381301563515672 4959137942631564976 11837459048433757557 4903781314684227919 17900964970917618460 12306404850327884620 15100205422917720623 15619996586552721982 5427449823969013662 9227815552172870637 9224146802216887925 11026725156547842756 12299796149582633415 2578379124381500021 13497753872330857712 801314009966255345 8517844458420602571 9176064986088382694 4852451257419726755 5370531246606209081 4371934244996382891 4503977327322417762 2564610012055482214 14806995172704935822 12417716531339825341 2773709739638194617 16989119760667861504 9637082410115452348 2677964864905438022 9028935406707318516 7575853311455258009 8629551205788424458 2491034979448402654 1162831414644540561 9764601772434437335 13176473965295972491 1146387533577978031 13479072298189269037 2608139969314155041 17862190268679394299 8938715305614548867 11350467717986570454 7004080692299202164 6603748196619365817 5850226628870899942 9791694246609347720 14266091136402032251 3128631824042204953 4482849377603965429 13141516232555051422 5491327464527919502 3470432286336137856 2655827319516337165 6571177226918396800 9824407431959178059 5302307011194659446 6442523473392049301 2933421171942016434 6877859686761582855 14029587766895047935 16526093695335163364 8024911886101730148 10619258885558615251 838126094761963930 2742556422948281086 10159647465296806122 17687566681807164740 5171790840683592165 15063132665111870287 1374409664380151857 6505724496203828204 15165766433699441665 11640880780550320876 17472018841212076562 1222244790823219152 7654468068768058161 8052752553390182591 7751909083571674976 10522596158323996301 8666795272480640343 3852734287807446472 7839843113521948491 9394350633471328411 12088666141204754453 3106802160790847887 2021707721259994191 10936489715197160845 10518442731898627527 13994540482753519023 585136183141637038 7999228297492205128 6582487920447906510 337141087702357523 13906274921925839874 12895721062095851126 9687423789210674434 4040018838732357309 5639634751943324041 15120741927674417129 16327795773562008280 769383176342217040 7931931109246956576 6395171905168762933 16305607276286182781 13010250528062612539 15415655489113457077 1695707111130784286 12343427818366687320 3886726413054570795 8574128734615202917 18061279652103243050 17971757002592365833 7254525881506587321 10402920101429287152 5754806342140751781 7076176993681841587 2581187246472538983 15622435697896020531 3673949876934035585 7924171123308659308 9628348114258379901 10865668644424971387 13884206984270808002 1320625284236321485 8651038546567832013 4112529633565354544 365059451564702789 1380803229534992722 3883670771792834724 8706266332647915413 7183565777062639741 15103777957182648847 12513677636332310943 5499392891089916225 6177493436763985121 11375188794676644491 9309334393691106868 8679952056457896563 17398749501969336587 11082312324286325974 2397046538594112290 6006590673407517719 3104444831744234508 10276291301854862648 1902955577022209618 3976709580004404034 4295629719022333547 15786164570795788528 11240318097051696904 7207498670648001329 16821836157540672865 6762488974564341713 18307771230432820730 7206765690344248415 14623481696198039519 7814917218087822334 6298730697245116083 7242665411364062943 7039674706098356669 5365028980667526282 4453674018996293739 129140601406751084 61865526485500267 255281782992370810 7027636159916732919 6425081999520941404 9107014973654575881 17046150532430699283 18032425899560586897 16499443216299944524 14533406095163841094 7742665207681997407 4252755517184204131 4704321367558235758 17038684974518492483 552161916557169515 218
next_genome_id: 5400
next_species_id: 7
threshold: 6
innovations:
  next_node: 9
  next_innovation: 14
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 7, 10], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [7, 5, 11], [8, 6, 13]]
  splits: [[0, 6, 8], [1, 5, 7]]
genomes:
  - id: 5300
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8942705629811774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4150408578928593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.264261118541857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.000318070222915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7255090921147177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.518377659640071, enabled: true}
  - id: 5301
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.438307580620748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7245624314425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3085043439429795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8997264167824981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34978502307882064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7161737545069683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3848549834978625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.832221716306548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7066102237552836, enabled: true}
  - id: 5302
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1046537328071118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4997215149785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7475233573021528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.77820761567542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17480577894648786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.298205486941199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5303
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.11446035537489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0276955912449344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3128567278606959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4644666791917458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.964047212932952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5304
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.475172962520008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7245624314425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0138148975776684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0930958180758896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2577790470747168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1516692483096633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1399379906624503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4542026154111927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.832221716306548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7066102237552836, enabled: true}
  - id: 5305
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1980063512689172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7939722424382083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.168504434304769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6939314871711442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.321628631529934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.000318070222915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5374681198904292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3899971404401956, enabled: true}
  - id: 5306
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2377613940849399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.6536248456566325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.709275678311447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3783378214575164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2850991528532152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9722860568490224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4025033610194861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.518377659640071, enabled: true}
  - id: 5307
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05232975801552309, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.26102303369531765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5911528242367963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0183846441188935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31400801626030533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6895838494738395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5867045475450442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1552321191817727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.761860970345999, enabled: true}
  - id: 5308
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2454761606329232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.710268792577663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1487557121195209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7016840027739926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5440228924984218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6214007406548374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.297173668477864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.028342653261233752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1552321191817727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.518377659640071, enabled: true}
  - id: 5309
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23443388131313742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2004741341023557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6536516277224647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4997215149785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0563249073533092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03997692118710772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2370428438047396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16702527699931782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.890751664071958, enabled: true}
  - id: 5310
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7779397524033276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3442581929729096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5436370591178931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.28121535984055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38833966660289526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1479151679516346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.393574536002438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7061320295001854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5814501297847396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0735775697984513, enabled: true}
  - id: 5311
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3495634304967008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.07423115076206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2983783227171548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4997215149785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48810794100614596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.057122331124677905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3003774696613508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8445349654265317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.298205486941199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.4344238898877038, enabled: true}
  - id: 5312
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7606787536587003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7939722424382083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6536516277224647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.145735697239221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8929101117947524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6334414391417846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4026257081765927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5374681198904292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0695097824666706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3899971404401956, enabled: true}
  - id: 5313
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7490933397930941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.474798069274457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2983783227171548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.327427833440221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4644666791917458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9474339212778493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6946308504682284, enabled: true}
  - id: 5314
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2377613940849399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.874944141134742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.570101595184327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.825082297997502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1372167860230058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5796771499847702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7475332165835503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6299286492360523, enabled: true}
  - id: 5315
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05232975801552309, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5911528242367963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7959922361661644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3941816131311655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6348070783804356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9432213162048246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8585882707608734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1552321191817727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.217936970310329, enabled: true}
  - id: 5316
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.438307580620748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7245624314425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3279830390154088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3756180684089117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7161737545069683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7808020984790904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.832221716306548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7066102237552836, enabled: true}
  - id: 5317
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7606787536587003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7939722424382083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6536516277224647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4237755308241917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6198946144943256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4026257081765927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5374681198904292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5155461083102875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.518377659640071, enabled: true}
  - id: 5318
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1265948625464657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.268931322176278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0276955912449344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.012316262237460157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8619331524932576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21025838714218853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8426716720802554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.761860970345999, enabled: true}
  - id: 5319
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3351041457522865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.535334361483363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8939055938085461, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4644666791917458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.964047212932952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5320
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.288688242539737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3607548518541882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7962531055076447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0511214188839109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4606942831327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5321
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7779397524033276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.058073686942058556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1386073545177866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4536721889287363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3748034576503221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0511214188839109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4606942831327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5814501297847396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.286426730937891, enabled: true}
  - id: 5322
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.438307580620748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9542065174139864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.906528966427786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7959922361661644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9432213162048246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17480577894648786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.046198904505217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5323
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7779397524033276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4190329229924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.450384080027201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.28121535984055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6214007406548374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6692587596245858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47196373357392984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5814501297847396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5324
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.226975210445736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4150408578928593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.264261118541857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0563249073533092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03997692118710772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3392335445175163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7255090921147177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.518377659640071, enabled: true}
  - id: 5325
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7606787536587003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.096839663046834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2151680535367202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7398135940064339, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0511214188839109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.436771331636568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3899971404401956, enabled: true}
  - id: 5326
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7779397524033276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3442581929729096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.450384080027201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0183846441188935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2200568922523285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7636222264880648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7061320295001854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5814501297847396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.89444901834968, enabled: true}
  - id: 5327
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2377613940849399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.396651896927921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0276955912449344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8486310344553327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1660845719966832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2207132817173623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2577861744151508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.165563390473746, enabled: true}
  - id: 5328
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1980063512689172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.07423115076206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6196887999530012, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4997215149785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7721416065731017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03997692118710772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8117552482238826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7616100600123838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.298205486941199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.890751664071958, enabled: true}
  - id: 5329
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2588590525819494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6921355386294665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9432213162048246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6493474307694571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9253372598990628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5330
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8495603195644613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.630780530431148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7437706457817008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.080329681771969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3970465885803722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7958498378589013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6315969743951078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47196373357392984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1552321191817727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.693707270655004, enabled: true}
  - id: 5331
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9155879794377049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.2380540084866265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.088134091459426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3128567278606959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8007519659263482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5017984988093964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.832221716306548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.528330245113505, enabled: true}
  - id: 5332
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17890038797386912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.264261118541857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7962531055076447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.000318070222915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4606942831327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0735775697984513, enabled: true}
  - id: 5333
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.438307580620748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3279830390154088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2132728659095342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3842721221670312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4644666791917458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.964047212932952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.761860970345999, enabled: true}
  - id: 5334
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.101002550867569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4150408578928593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5873054715091245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.083254397207828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0511214188839109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9389148907804988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.937304994115964, enabled: true}
  - id: 5335
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.320841661158148, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.710268792577663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.906528966427786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7959922361661644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.297173668477864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10130168202209411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.312543193986468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9530983965476656, enabled: true}
  - id: 5336
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5304063369358734, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0563249073533092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.002526241718996486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.469835245507388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0693305780098605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.890751664071958, enabled: true}
  - id: 5337
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05232975801552309, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4190329229924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.942965514189775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0183846441188935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2200568922523285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6348070783804356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6895838494738395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3848549834978625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.832221716306548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7066102237552836, enabled: true}
  - id: 5338
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8942705629811774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7939722424382083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1927222159750626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.951730321080423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0243880000165735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6198946144943256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8574780891694388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7255090921147177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9189674365937726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.518377659640071, enabled: true}
  - id: 5339
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7779397524033276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3442581929729096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.450384080027201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.28121535984055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5305064164333464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7636222264880648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7061320295001854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5814501297847396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.153413189326848, enabled: true}
  - id: 5340
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0421945553183716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06959410084944642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.096839663046834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2200568922523285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15393363949667638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6895838494738395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5382131938996055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0783971488640143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5341
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3196910853175632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7939722424382083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1791759902148473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4018999517285873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0505758920977154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6198946144943256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4026257081765927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5374681198904292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.985376850472946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.475513143301812, enabled: true}
  - id: 5342
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.438307580620748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.906528966427786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.770571845855039, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.000318070222915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23634413250719627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5343
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7438137764991193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4150408578928593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.450384080027201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.264261118541857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3399823909981308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7061320295001854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5344
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7396201804855287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4190329229924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6236258349236954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2322690063187536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6332173064904846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3700875774678052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9432213162048246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8701613838531442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1552321191817727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5345
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7023396149401557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.2380540084866265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6772544581255895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6715897348141348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.000318070222915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3848549834978625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.832221716306548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.518377659640071, enabled: true}
  - id: 5346
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1441446682444532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0749369765184746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.28121535984055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0347657560291732, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1499910488100278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.013511212733312128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5687518542952352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7379186014578756, enabled: true}
  - id: 5347
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0333046709590707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.815937229781315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.906528966427786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9930690612282111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9432213162048246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10130168202209411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.212186672759734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.837208167436127, enabled: true}
  - id: 5348
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7606787536587003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7135594649281107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.570101595184327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4018999517285873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3745987033281108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6198946144943256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.095511807207563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4248256360540075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3899971404401956, enabled: true}
  - id: 5349
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7640924045220254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7782282195236203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1576638116517597, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4775177692010697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9133998645557322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.563338596830439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10130168202209411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404557630858407, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.175473856236576, enabled: true}
  - id: 5350
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7606787536587003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.24177455513414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6536516277224647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.080329681771969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11026035644086662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.857356839438678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5374681198904292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6753725838688032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.4342237335569545, enabled: true}
  - id: 5351
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05232975801552309, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5911528242367963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0183846441188935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2200568922523285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6348070783804356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0511214188839109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0630749488230138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2766161601634574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7938266371653504, enabled: true}
  - id: 5352
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5108793585432325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2605249091949973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7475233573021528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.77820761567542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27964634964826357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7073562326343985, enabled: true}
  - id: 5353
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.352799272821267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21610131732821736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3128567278606959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8007519659263482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4606942831327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0783971488640143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5354
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5028738242978342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5263657322866093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1487557121195209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0183846441188935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6943810670544042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0980805642935638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6692587596245858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1298355553720722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8479458936859263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3790144154451034, enabled: true}
  - id: 5355
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5498102030153942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.1862711980111085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7526208260838134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3932408146847237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7962531055076447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0511214188839109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0630749488230138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2766161601634574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.4188496575554983, enabled: true}
  - id: 5356
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7779397524033276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.906528966427786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.28121535984055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1333760137569353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37570018048800957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7636222264880648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7061320295001854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5814501297847396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8640949183683677, enabled: true}
  - id: 5357
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.475172962520008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.2380540084866265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.080329681771969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.77737444482799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7958498378589013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.345222308750443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3848549834978625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.452833612837214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.087809765954685, enabled: true}
  - id: 5358
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.505270152929006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4190329229924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.538205333021883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.18344783647606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0993586055241318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3307174703956925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2583779493576086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.832221716306548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.252719579903507, enabled: true}
  - id: 5359
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5028738242978342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6236258349236954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7959922361661644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.955431125149129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9791903511625539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9432213162048246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8701613838531442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8479458936859263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5360
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.436520756032685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4190329229924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7177299503689271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0183846441188935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2200568922523285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6214007406548374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6692587596245858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35163658887096494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1552321191817727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.252719579903507, enabled: true}
  - id: 5361
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.438307580620748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.906528966427786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7959922361661644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.012018706767643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.964047212932952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.761860970345999, enabled: true}
  - id: 5362
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.436520756032685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4190329229924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1487557121195209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2999609612079204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2200568922523285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7962531055076447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0511214188839109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47196373357392984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6175500100614797, enabled: true}
  - id: 5363
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.438307580620748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.874944141134742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.570101595184327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.304932778547808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09605010154543048, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.141055077459302, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9496787444597024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.046198904505217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5364
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3351041457522865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0276955912449344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.096839663046834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6631277165187939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7962531055076447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.164166731787576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4606942831327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6715207210775274, enabled: true}
  - id: 5365
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7779397524033276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3442581929729096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.450384080027201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.28121535984055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7636222264880648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5804663695111612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8858076356864975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.5198755409335987, enabled: true}
  - id: 5366
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.693484943531327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7477751487308697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3128567278606959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.297173668477864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6138688047212227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.832221716306548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.518377659640071, enabled: true}
  - id: 5367
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5028738242978342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.477857267437531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9282863466780695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9930690612282111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3932408146847237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3691651306995544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2452048854011637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1507615601249508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.046198904505217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5368
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.438307580620748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.874944141134742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.570101595184327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7282022522521823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1372167860230058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5796771499847702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0630749488230138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2766161601634574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6218763477858147, enabled: true}
  - id: 5369
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1980063512689172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.07423115076206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6536516277224647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4997215149785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3003774696613508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06910573492815411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.298205486941199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.890751664071958, enabled: true}
  - id: 5370
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.044307076144120355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6083893797270186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5911528242367963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0183846441188935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7114224818171668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6840419594042164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6895838494738395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7255090921147177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.518377659640071, enabled: true}
  - id: 5371
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5028738242978342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.477857267437531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9282863466780695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9930690612282111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8865636267176769, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3691651306995544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9432213162048246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3603368415824145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.046198904505217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5372
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5028738242978342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7182025331265383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6236258349236954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3443845938440984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.312912106276536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3003774696613508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8701613838531442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5124951823459098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5373
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.150170404753169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4190329229924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9020535872207829, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0183846441188935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8905780775501908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6348070783804356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6895838494738395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47196373357392984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1552321191817727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.217936970310329, enabled: true}
  - id: 5374
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3495634304967008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.07423115076206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.353427172871081, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6631277165187939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3003774696613508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16702527699931782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.393772323432773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0735775697984513, enabled: true}
  - id: 5375
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1980063512689172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7939722424382083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6378885605691729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1443198094823981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0563249073533092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03997692118710772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1748017084373836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5294722657231317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.890751664071958, enabled: true}
  - id: 5376
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9369851766607833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9850539048769598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5944476588226295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4018999517285873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7475233573021528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.77820761567542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17480577894648786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.299997153132436, enabled: true}
  - id: 5377
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.945591259129855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.096839663046834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7475233573021528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3458451026791797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17480577894648786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5378
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9981765322837544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.297173668477864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6367643609993763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5845321416129656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5379
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06687431391826923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.096839663046834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7475233573021528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.039870706256166843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17480577894648786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.422667374218924, enabled: true}
  - id: 5380
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.096839663046834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2428923972973434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3128567278606959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7522041465172378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3812534266775627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0783971488640143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37918851183168734, enabled: true}
  - id: 5381
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.438307580620748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7245624314425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7536710810474216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.080329681771969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5902744870892637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7161737545069683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3848549834978625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3327896564471438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7066102237552836, enabled: true}
  - id: 5382
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1980063512689172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.710268792577663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.28121535984055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6695932115875598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.000318070222915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.138029792997696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.832221716306548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.890751664071958, enabled: true}
  - id: 5383
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1980063512689172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48869398347152837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4030487397109574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7962531055076447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.000318070222915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18333579366939293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2766161601634574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.890751664071958, enabled: true}
  - id: 5384
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2377613940849399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.366522033700112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.570101595184327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3783378214575164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1372167860230058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.109369163158499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4025033610194861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.165563390473746, enabled: true}
  - id: 5385
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8958606692915123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.096839663046834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3814823739152162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7475233573021528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0756273178619542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17480577894648786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5386
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3495634304967008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8144543462517824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.906528966427786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9896577162792446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5546186388002339, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3003774696613508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10130168202209411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.046198904505217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23280368673950957, enabled: true}
  - id: 5387
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7779397524033276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3442581929729096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7670634195523498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8407460218673206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7636222264880648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7061320295001854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8928463868553465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5388
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3064904835445872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.366522033700112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8060489479391788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7962531055076447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3522107787958197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5072561063428824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.4188496575554983, enabled: true}
  - id: 5389
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0650753456442428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.239841200128306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2983783227171548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7959922361661644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8063707246643101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9133998645557322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5957006352283574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1833027319552251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8479458936859263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.890751664071958, enabled: true}
  - id: 5390
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.438307580620748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6536516277224647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8141566582504876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0563249073533092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7962531055076447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.000318070222915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16702527699931782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.013636851153134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.295688038677527, enabled: true}
  - id: 5391
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1649803859781822, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.477857267437531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9282863466780695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7477471697657656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47708011399050565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3003774696613508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21749535781389404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.594089037256398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.079904712950789, enabled: true}
  - id: 5392
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.108813453197207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.689470225419557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0276955912449344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.080329681771969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1372167860230058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.286647519105986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3848549834978625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.964047212932952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7066102237552836, enabled: true}
  - id: 5393
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3351041457522865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0276955912449344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9727927765513908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4644666791917458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.964047212932952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.203301280703183, enabled: true}
  - id: 5394
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6742825303643831, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.660518113735052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7959922361661644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0289808284636481, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2331585004088588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10130168202209411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.046198904505217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5395
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.264261118541857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3709364786234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11867782592634524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49017449811866665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7255090921147177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.212101214572276, enabled: true}
  - id: 5396
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3351041457522865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.2380540084866265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0887926893379984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.890953028407216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.345677287391295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3848549834978625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.832221716306548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.959010065574386, enabled: true}
  - id: 5397
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2797855087236652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6536516277224647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4997215149785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6332173064904846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9133998645557322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9432213162048246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16702527699931782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8479458936859263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.890751664071958, enabled: true}
  - id: 5398
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7779397524033276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.874944141134742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3176463583724374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8258881838380105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5796771499847702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14095092339816706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4277825202898646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.315277613874074, enabled: true}
  - id: 5399
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3351041457522865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9546387331245185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4644666791917458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.964047212932952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.761860970345999, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 11
    created: 0
    members: [5300, 5301, 5302, 5303, 5304, 5305, 5306, 5307, 5308, 5309, 5310, 5311, 5312, 5313, 5314, 5315, 5316, 5317, 5318, 5319, 5320, 5321, 5322, 5323, 5324, 5325, 5326, 5327, 5328, 5329, 5330, 5331, 5332, 5333, 5334, 5335, 5336, 5337, 5338, 5339, 5340, 5341, 5342, 5343, 5344, 5345, 5346, 5347, 5348, 5349, 5350, 5351, 5352, 5353, 5354, 5355, 5356, 5357, 5358, 5359, 5360, 5361, 5362, 5363, 5364, 5365, 5366, 5367, 5368, 5369, 5370, 5371, 5372, 5373, 5374, 5375, 5376, 5377, 5378, 5379, 5380, 5381, 5382, 5383, 5384, 5385, 5386, 5387, 5388, 5389, 5390, 5391, 5392, 5393, 5394, 5395, 5396, 5397, 5398, 5399]
    representative:
      id: 5240
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.287709540649731, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.010600726335189, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2068389211799917, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.080329681771969, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8251548093995681, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3588644280791577, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.0979817159229196, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.08556058635404507, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.1579309215615456, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.0105542825215625, enabled: true}
champion:
  fitness: 10
  generation: 11
  genome:
    id: 1194
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.272618746139762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3239501955694993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31997583061440515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.643920306929849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3482289188000659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3162728197342164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5470208733131063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2946430364335895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1409079894280515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0377125770136773, enabled: true}
history:
  - [0, 0.8098154000889461, 0.017726615518476648, 0.10425008527113482, 0, 95, 1, 6, 10, 0]
  - [1, 0.8098154000889461, 0.010188224224804487, 0.0824381389182075, 0, 100, 1, 6, 10, 0]
  - [2, 6.43877708454071, 0.08362853829971323, 0.647299379499291, 0, 203, 1, 6, 10, 0]
  - [3, 6.43877708454071, 0.07355800205866254, 0.6419642304682048, 0, 300, 1, 6, 10, 0]
  - [4, 6.43877708454071, 0.13295258913685137, 0.8284048327339386, 0, 400, 1, 6, 10, 0]
  - [5, 6.43877708454071, 0.13372399741027693, 0.7159871589444391, 0, 500, 1, 6, 10, 0]
  - [6, 6.43877708454071, 0.2022664314281517, 0.8300788218906355, 0, 600, 1, 6, 10, 0]
  - [7, 8.495421434158603, 0.4759325809145134, 1.4486717012527712, 0, 710, 1, 6, 10, 0]
  - [8, 8.495421434158603, 0.3681387401362182, 1.3080186824537723, 0, 800, 1, 6, 10, 0]
  - [9, 9.991177697215058, 0.480332140829087, 1.5334463588632812, 0, 930, 1, 6, 10, 0]
  - [10, 9.991177697215058, 0.43631695523013264, 1.5468306944673669, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 0.5503663458997144, 1.6563505428451106, 0, 1194, 1, 6, 10, 0]
  - [12, 10, 0.31250733333392544, 1.3120900923696643, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 0.3763969342540963, 1.361117613570659, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 0.6049697725178848, 1.871668832915743, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 0.6608207032108068, 1.7358081975690982, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 0.48728968943363526, 1.4374056617029736, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 0.6491372063446152, 1.7727158685281417, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 1.3279097482171611, 2.515104061796693, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.946559645026272, 2.3069398264232337, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 0.5142584320805675, 1.656061941451395, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 0.8324491341267514, 1.8391184574205695, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.897059078381385, 2.0610247892950833, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 0.7149495212039753, 1.9889726090374003, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 0.8125332749134752, 2.024037829486461, 0, 2400, 1, 6, 10.01, 0.01]
  - [25, 10, 0.786649022348718, 1.8410199184630673, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.6926191578262876, 1.9216574122227736, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 0.6582821862931668, 1.6599757480855473, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 0.4163784169266894, 1.2723626158540402, 0, 2800, 2, 6, 10, 0]
  - [29, 10, 0.43874633399116286, 1.2739216857644449, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 0.8686813805856721, 2.036439650809855, 0, 3000, 2, 6, 10, 0]
  - [31, 10, 0.6392832524801296, 1.891024783727752, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.6243199380466894, 1.634476003122176, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.8391853007486816, 1.949926071547472, 0, 3300, 2, 6, 10, 0]
  - [34, 10, 1.4127001524295886, 2.8808843476896304, 0, 3400, 3, 6, 10, 0]
  - [35, 10, 1.0630864619054636, 2.4553422521034185, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 0.8067432011418352, 2.2120902607514137, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 0.4617789773665733, 1.5017970798679283, 0, 3700, 3, 6, 10, 0]
  - [38, 10, 3.3140832193811023, 3.7044978445490138, 0, 3800, 2, 6, 10, 0]
  - [39, 10, 1.9495892430205157, 3.0258149434103125, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 2.364842339357745, 3.380108833827126, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 1.816045324474791, 2.9012634307607152, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 2.300495721196911, 3.21849530227157, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 1.8450963290454476, 3.151416043058249, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 2.8487762202603877, 3.8799386953301163, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 2.8117236595042594, 3.7407224175492884, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 2.171446814359892, 3.600442283956689, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 2.0307761912603928, 3.4572775057335967, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 2.73077641848546, 3.7034647917430097, 0, 4800, 1, 6, 10.01, 0.01]
  - [49, 10, 2.782888062025295, 3.704790816650227, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 2.3896577600626183, 3.7052898945746677, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 2.6668394401905773, 3.7824580086856896, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 2.672601145582704, 4.020918853511282, 0, 5200, 1, 6, 10, 0]
# checksum fnv1a64 30cf90c9d5c8deb4
